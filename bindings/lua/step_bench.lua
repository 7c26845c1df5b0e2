-- make bench: ns per ControllerState:step through Lua (a table in, the targets into the caller's table:
-- st:step(s, out), no allocation per call), the best of 5 runs of 200,000.
local nb = require "neatbiped"
local loop = dofile((os.getenv("NB_ROOT") or ".") .. "/examples/lua/controller_loop.lua")
local doc <close> = nb.ChampionDocument.load(arg[1])
local g <close> = doc:genome()
local body <close> = nb.Morphology.from_name(doc:morph_name())
local tc <close> = doc:trial()
local sc <close> = nb.ControllerScales.for_morph(body)
local c <close> = nb.Controller(g)
local st <close> = nb.ControllerState(c, sc)
st:set_filter(tc.output_tau_s, tc.control_period_s)
st:set_clock(tc.clock_hz, tc.control_period_s)   -- a 13-input genome's clock (0: none)
st:set_clock_reset(tc.clock_reset)               -- foot strikes restart it (0: a free clock)
local s, out = {}, {}
loop.sensors(1, s)
local n, best = 200000, math.huge
for _ = 1, n do st:step(s, out) end
for _ = 1, 5 do
  local t0 = os.clock()
  for _ = 1, n do st:step(s, out) end
  best = math.min(best, (os.clock() - t0) / n * 1e9)
end
print(string.format("%.1f", best))
