-- Creates and drops objects: closed at once (<close>), or left to the collector (__gc). Prints the
-- live C handles and Lua's memory after each round.   lua5.4 examples/lua/gc_stress.lua 10000
local nb = require "neatbiped"
local M = {}

-- n rounds of a genome, its controller, a state and a trial config (with its biped child)
function M.round(n, close, cfg, scales)
  for i = 1, n do
    if close then
      local g <close> = nb.Genome.minimal(cfg, i)
      local c <close> = nb.Controller(g)
      local st <close> = nb.ControllerState(c, scales)
      local tc <close> = nb.TrialConfig()
      local bc <close> = tc.biped
    else
      local g = nb.Genome.minimal(cfg, i)
      local c = nb.Controller(g)
      local _ = nb.ControllerState(c, scales)
      local _ = nb.TrialConfig().biped
    end
  end
end

-- resident memory of this process, kB (Linux), or -1
function M.rss_kb()
  local f = io.open("/proc/self/status")
  if not f then return -1 end
  local kb = f:read("a"):match("VmRSS:%s*(%d+)")
  f:close()
  return tonumber(kb) or -1
end

function M.settle()
  collectgarbage("collect")
  collectgarbage("collect")
  return nb.live_objects(), collectgarbage("count")
end

if not pcall(debug.getlocal, 4, 1) then
  local n = tonumber(arg[1] or "10000")
  local cfg <close> = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)
  local m <close> = nb.Morphology.from_name("female-p50")
  local sc <close> = nb.ControllerScales.for_morph(m)
  local base = nb.live_objects()
  for r = 0, tonumber(arg[2] or "4") - 1 do
    M.round(n, r % 2 == 0, cfg, sc)
    local live, kb = M.settle()
    print(string.format("round %d (%s): live handles %d, Lua memory %.0f kB, rss %d kB", r,
                        r % 2 == 0 and "closed" or "dropped", live - base, kb, M.rss_kb()))
  end
end
return M
