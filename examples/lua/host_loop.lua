-- The script of examples/lua_host.c: loads a champion and drives the simulated biped's control
-- loop (sensors -> controller -> targets -> 17 physics steps), one line per simulated second.
-- The host sets CHAMPION and SECONDS; host_print is the host's output function.
local nb = require "neatbiped"
local path, seconds = CHAMPION or "data/champions/v6/male-p50.json", SECONDS or 10
local out = host_print or print

local doc <close> = nb.ChampionDocument.load(path)
local g <close> = doc:genome()
local body <close> = nb.Morphology.from_name(doc:morph_name())
local tc <close> = doc:trial()
local biped <close> = nb.Biped(body, tc.biped)
local scales <close> = nb.ControllerScales.for_morph(body)
local ctrl <close> = nb.Controller(g)
local st <close> = nb.ControllerState(ctrl, scales)
st:set_filter(tc.output_tau_s, tc.control_period_s)
st:set_clock(tc.clock_hz, tc.control_period_s)   -- a 13- or 16-input genome's clock (0: none)
st:set_clock_reset(tc.clock_reset)               -- foot strikes restart it (0: a free clock)

local ankles = ctrl:num_outputs() == nb.controller_outputs_for(1)   -- trial.ankle_outputs
local steps = math.floor(tc.control_period_s / biped:dt() + 0.5)   -- physics steps per control tick
local next_report = 1.0
while biped:time() < seconds - 1e-9 do
  biped:set_targets(st:step(biped:sensors()))   -- all 19 sensor values: a vestibular genome reads the waist's angles
  if ankles then biped:set_ankle_targets(st:ankle_targets()) end   -- a 6-output genome drives the ankles too
  biped:step(steps)
  if biped:time() >= next_report - 1e-9 then
    local com = biped:com()
    out(string.format("t %5.2f s  com x %+.3f y %+.3f z %.3f m", biped:time(), com[1], com[2], com[3]))
    next_report = next_report + 1.0
  end
end
