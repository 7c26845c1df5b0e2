-- ControllerState:step(sensors, out): the targets written into the caller's table, the same values
-- as step(sensors)'s new table, and no memory allocated per call.
local H = require "helper"
local nb = require "neatbiped"
local loop = require "controller_loop"

local function state(path)
  local doc <close> = nb.ChampionDocument.load(path)
  local body <close> = nb.Morphology.from_name(doc:morph_name())
  local tc <close> = doc:trial()
  local scales = nb.ControllerScales.for_morph(body)
  local ctrl = nb.Controller(doc:genome())
  local st = nb.ControllerState(ctrl, scales)
  st:set_filter(tc.output_tau_s, tc.control_period_s)
  st:set_clock(tc.clock_hz, tc.control_period_s)   -- a 13-input genome's clock (0: none)
  st:set_clock_reset(tc.clock_reset)               -- foot strikes restart it (0: a free clock)
  return st
end

describe("ControllerState:step into a caller's table", function()
  local path = H.data("champions/v6/female-p50.json")

  it("gives step(sensors)'s values and returns the caller's table", function()
    local a, b = state(path), state(path)
    local s, x, out = {}, 7, {}
    for _ = 1, 1000 do
      x = loop.sensors(x, s)
      local fresh = a:step(s)
      local same = b:step(s, out)
      assert.is_true(rawequal(same, out))
      assert.are.equal(7, #out)
      for i = 1, 7 do assert.are.equal(fresh[i], out[i]) end
    end
    local e = H.error_of(b.step, b, {1, 2, 3}, out)   -- a short sensor table: the library's error
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("19 needed (or 16", 1, true), e.message)
  end)

  it("keeps its Controller (and a NetworkState its Network) alive after the caller drops them", function()
    local st = state(path)                            -- its Controller is a local of state() only
    local ns
    do
      local doc <close> = nb.ChampionDocument.load(path)
      ns = nb.NetworkState(nb.Network(doc:genome()))
    end
    collectgarbage()
    collectgarbage()
    local s, out = {}, {}
    loop.sensors(5, s)
    st:step(s, out)                                   -- used the freed Controller before (a crash)
    assert.are.equal(7, #out)
    local y = ns:step_into({0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1}, ns:num_outputs())
    assert.is_true(#y > 0)
  end)

  it("allocates nothing per call: collectgarbage('count') stays flat over 100,000 steps", function()
    local st = state(path)
    local s, out = {}, {}
    loop.sensors(3, s)
    st:step(s, out)                                   -- the table's 7 slots exist from here on
    collectgarbage()
    collectgarbage("stop")
    local before = collectgarbage("count")
    for _ = 1, 100000 do st:step(s, out) end
    local after = collectgarbage("count")
    collectgarbage("restart")
    assert.is_true(after - before <= 0, string.format("grew by %.1f KB", after - before))
  end)
end)
