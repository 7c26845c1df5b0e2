-- Ankles under the networks (issue 13, trial.ankle_outputs) from Lua: a 6-output controller stepped
-- beside a Trial with ankle_outputs 1 gives the trial's 7 targets and 4 ankle targets to the bit; the
-- shapes must match; Biped:set_ankle_targets moves the ankles and refuses NaN, naming the target.
local H = require "helper"
local nb = require "neatbiped"

describe("the ankles", function()
  it("controller_outputs_for", function()
    assert.are.equal(4, nb.controller_outputs_for(0))
    assert.are.equal(6, nb.controller_outputs_for(1))
    assert.are.equal(4, nb.NB_BIPED_ANKLE_TARGETS)
    local e = H.error_of(nb.controller_outputs_for, 2)
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("ankles = 2", 1, true), e.message)
  end)

  it("a 6-output state steps as the trial, ankles included", function()
    local cfg <close> = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.controller_outputs_for(1))
    local g <close> = nb.Genome.minimal(cfg, 3)
    local ctrl <close> = nb.Controller(g)
    local m <close> = nb.Morphology.from_name("male-p50")
    local sc <close> = nb.ControllerScales.for_morph(m)
    local st <close> = nb.ControllerState(ctrl, sc)
    local tc <close> = nb.TrialConfig()
    assert.are.equal(6, ctrl:num_outputs())
    tc.ankle_outputs = 1
    tc.fall_on_touch = 0
    local t <close> = nb.Trial(g, m, tc, 1.0)
    local view <close> = t:biped()
    local moved, ticks = 0, 0
    for k = 1, 40 do
      ticks = k
      local a = st:step(view:sensors())
      local done = t:tick()
      local b = t:targets()
      for i = 1, 7 do assert.are.equal(b[i], a[i], "tick " .. k) end
      local x, y = st:ankle_targets(), t:ankle_targets()
      for i = 1, 4 do
        assert.are.equal(y[i], x[i], "tick " .. k)
        if math.abs(x[i] - 0.5) > 0.02 then moved = moved + 1 end
      end
      if done == 1 or done == true then break end   -- the trial has ended (a fall): its targets stay
    end
    assert.is_true(ticks >= 5, ticks .. " ticks")
    assert.is_true(moved > ticks, moved .. " ankle targets off 0.5 in " .. ticks .. " ticks")
    tc.ankle_outputs = 0
    local e = H.error_of(nb.Trial, g, m, tc, 0.0)
    assert.truthy(e.message:find("6 outputs and the trial's ankle_outputs is 0", 1, true), e.message)
  end)

  it("Biped:set_ankle_targets moves the ankles and refuses NaN", function()
    local m <close> = nb.Morphology.from_name("male-p50")
    local b <close> = nb.Biped(m)
    b:set_harness(1.0)
    local e = H.error_of(b.set_ankle_targets, b, {0.5, 0 / 0, 0.5, 0.5})
    assert.truthy(e.message:find("ankle_r_coronal", 1, true), e.message)
    b:set_ankle_targets({0.9, 0.5, 0.5, 0.1})
    b:step(150)
    local a = b:joint_angles()
    assert.is_true(a[nb.NB_DOF_ANKLE_R_SAGITTAL + 1] > 0.5, tostring(a[nb.NB_DOF_ANKLE_R_SAGITTAL + 1]))
    assert.is_true(a[nb.NB_DOF_ANKLE_L_CORONAL + 1] < -0.15, tostring(a[nb.NB_DOF_ANKLE_L_CORONAL + 1]))
  end)
end)
