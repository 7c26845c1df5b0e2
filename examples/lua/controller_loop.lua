-- A champion's controller in a host loop: 16 sensor values in (19 with the vestibular sense: the
-- waist's roll, pitch and yaw appended), 7 targets out, every tick. The
-- sensors are tests/bindings/nbref.c's pseudo-random sequence, so the outputs can be compared with
-- C's bit for bit.   lua5.4 examples/lua/controller_loop.lua data/champions/v6/female-p50.json 10000 7
local nb = require "neatbiped"
local M = {}

local function next_u64(x)                          -- nbref's xorshift64* (64-bit wrapping integers)
  x = x ~ (x >> 12)
  x = x ~ (x << 25)
  x = x ~ (x >> 27)
  return x, x * 2685821657736338717
end

-- nbref's n sensor values of one tick into s (n: 16, the default, or 19 with the waist's angles);
-- returns the new state
function M.sensors(x, s, n)
  local v
  for i = 1, n or 16 do
    x, v = next_u64(x)
    s[i] = (v >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0
  end
  s[8] = s[8] > 0 and -1.0 or 1.0
  s[9] = s[9] > 0 and -1.0 or 1.0
  return x
end

-- steps the champion's controller ticks times; the hash of every output (nbref's) and the last targets
function M.run(champion, ticks, seed)
  local doc <close> = nb.ChampionDocument.load(champion)
  local g <close> = doc:genome()
  local body <close> = nb.Morphology.from_name(doc:morph_name())
  local tc <close> = doc:trial()
  local scales <close> = nb.ControllerScales.for_morph(body)
  local ctrl <close> = nb.Controller(g)
  local st <close> = nb.ControllerState(ctrl, scales)
  st:set_filter(tc.output_tau_s, tc.control_period_s)
  st:set_clock(tc.clock_hz, tc.control_period_s)   -- a 13- or 16-input genome's clock (0: none)
  st:set_clock_reset(tc.clock_reset)               -- foot strikes restart it (0: a free clock)
  local _, vestibular = nb.controller_inputs_layout(ctrl:num_inputs())
  local n = vestibular and nb.NB_SENSOR_COUNT or nb.NB_SENSOR_COUNT_NO_ANGLES   -- 19 or 16
  local s, x, h, out = {}, seed, 1469598103934665603, {}
  for _ = 1, ticks do
    x = M.sensors(x, s, n)
    st:step(s, out)                                 -- into the caller's table: no allocation per tick
    for i = 1, 7 do h = (h ~ string.unpack("<i8", string.pack("<d", out[i]))) * 1099511628211 end
  end
  return h, out
end

if not pcall(debug.getlocal, 4, 1) then
  local h, out = M.run(arg[1] or "data/champions/v6/female-p50.json", tonumber(arg[2] or "10000"),
                       math.tointeger(tonumber(arg[3] or "1")))
  local line = {string.format("%u", h)}
  for i = 1, 7 do line[#line + 1] = string.format("%.17g", out[i]) end
  print(table.concat(line, " "))
end
return M
