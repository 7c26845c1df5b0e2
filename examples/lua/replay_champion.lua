-- Loads a champion file and replays its trial (its body, its trial settings, harness off), as
-- build/bin/replay does.   lua5.4 examples/lua/replay_champion.lua data/champions/v6/male-p50.json
local nb = require "neatbiped"
local M = {}

function M.replay(path)
  local doc <close> = nb.ChampionDocument.load(path)
  local genome <close> = doc:genome()
  local body <close> = nb.Morphology.from_name(doc:morph_name() or "female-p50")
  local trial <close> = doc:trial() or nb.TrialConfig()
  return nb.run_trial(genome, body, trial, 0.0)
end

if not pcall(debug.getlocal, 4, 1) then          -- run as a script, not required
  local r = M.replay(arg[1] or "data/champions/v6/male-p50.json")
  print(string.format("distance_m %.17g fitness %.17g ticks %d termination %s", r.distance_m, r.fitness, r.ticks,
                      r:termination_name()))
end
return M
