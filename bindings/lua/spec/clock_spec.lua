-- The controller's clock (issue 13) from Lua: a 13-input champion's controller with its recorded
-- clock (examples/lua/controller_loop.lua sets it) gives C's outputs (tests/bindings/nbref.c), and
-- ControllerState:set_clock refuses an 11-input controller, naming its input count; with phase
-- resetting (trial clock_reset, set_clock_reset) the same, and set_clock_reset's refusals.
local H = require "helper"
local nb = require "neatbiped"

-- a controller of a minimal genome with num_inputs inputs and its state; every handle closed
-- after f(ctrl, st) (no garbage left for the later specs' handle counts)
local function with_state(num_inputs, f)
  local cfg <close> = nb.NeatConfig(num_inputs, nb.NB_CONTROLLER_NUM_OUTPUTS)
  local g <close> = nb.Genome.minimal(cfg, 1)
  local m <close> = nb.Morphology.from_name("female-p50")
  local sc <close> = nb.ControllerScales.for_morph(m)
  local ctrl <close> = nb.Controller(g)
  local st <close> = nb.ControllerState(ctrl, sc)
  f(ctrl, st)
end

describe("the controller's clock", function()
  it("a 13-input champion with a clock gives C's outputs over 10,000 ticks", function()
    local path = os.tmpname()
    H.run(H.ref, "clockchamp", path)                 -- 13 inputs, trial clock_hz 0.9, output_tau_s 0.1
    do
      local doc <close> = nb.ChampionDocument.load(path)
      local tc <close> = doc:trial()
      local g <close> = doc:genome()
      local ctrl <close> = nb.Controller(g)
      assert.are.equal(0.9, tc.clock_hz)
      assert.are.equal(13, ctrl:num_inputs())
    end
    H.host_loop_matches_c(path)
    os.remove(path)
  end)

  it("a champion with phase resetting gives C's outputs over 10,000 ticks, not the free clock's", function()
    local path, free = os.tmpname(), os.tmpname()
    H.run(H.ref, "clockchamp", path, "1")            -- the same genome, trial clock_reset 1
    H.run(H.ref, "clockchamp", free, "0")
    do
      local doc <close> = nb.ChampionDocument.load(path)
      local tc <close> = doc:trial()
      assert.are.equal(1, tc.clock_reset)
    end
    local ref = H.host_loop_matches_c(path)
    local hf = require("controller_loop").run(free, 10000, 7)
    os.remove(path)
    os.remove(free)
    assert.are_not.equal(ref, string.format("%u", hf))
  end)

  it("set_clock_reset refuses an 11-input controller and values other than 0 and 1", function()
    with_state(nb.NB_CONTROLLER_NUM_INPUTS, function(ctrl, st)
      local e = H.error_of(st.set_clock_reset, st, 1)
      assert.are.equal("NB_ERR_INVALID_ARG", e.name)
      assert.truthy(e.message:find("11 inputs", 1, true), e.message)
      st:set_clock_reset(0)                           -- a free clock: allowed on any controller
    end)
    with_state(nb.NB_CONTROLLER_NUM_INPUTS + nb.NB_CONTROLLER_NUM_CLOCK_INPUTS, function(ctrl, st)
      local e = H.error_of(st.set_clock_reset, st, 2)
      assert.truthy(e.message:find("on = 2", 1, true), e.message)
      st:set_clock(0.9)
      st:set_clock_reset(1)
    end)
  end)

  it("set_clock refuses an 11-input controller, naming the input count", function()
    with_state(nb.NB_CONTROLLER_NUM_INPUTS, function(ctrl, st)
      assert.are.equal(11, ctrl:num_inputs())
      local e = H.error_of(st.set_clock, st, 0.9)
      assert.are.equal("NB_ERR_INVALID_ARG", e.name)
      assert.truthy(e.message:find("11 inputs", 1, true), e.message)
      st:set_clock(0.0)                               -- no clock: allowed on any controller
    end)
  end)

  it("set_clock checks its ranges on a 13-input controller", function()
    with_state(nb.NB_CONTROLLER_NUM_INPUTS + nb.NB_CONTROLLER_NUM_CLOCK_INPUTS, function(ctrl, st)
      assert.are.equal(13, ctrl:num_inputs())
      st:set_clock(0.9)
      st:set_clock(0.9, 0.07)
      local e = H.error_of(st.set_clock, st, 11.0)
      assert.truthy(e.message:find("out of range", 1, true), e.message)
      e = H.error_of(st.set_clock, st, 0.9, 0.0)
      assert.truthy(e.message:find("period_s", 1, true), e.message)
    end)
  end)
end)
