-- Session 16's recorded settings from Lua: trial.output_noise (and sensor_noise's field) (motor noise on every target a trial sends,
-- seeded by push_seed): default 0, refused outside [0, 0.2] naming the field, in the JSON; a trial under
-- it repeats to the bit and differs from one without it; with push_trials and no pushes the fitness is
-- the mean of the seeds' trials.
local H = require "helper"
local nb = require "neatbiped"

describe("output_noise", function()
  it("the field", function()
    local tc <close> = nb.TrialConfig()
    assert.are.equal(0.0, tc.output_noise)
    tc.output_noise = 0.02
    tc:validate()
    assert.truthy(tc:to_json():find('"output_noise":0.02', 1, true))
    tc.output_noise = 0.3
    local e = H.error_of(function() tc:validate() end)
    assert.truthy(e.message:find("output_noise", 1, true), e.message)
    tc.output_noise = 0.0
    assert.are.equal(0.0, tc.sensor_noise)
    tc.sensor_noise = 0.3
    e = H.error_of(function() tc:validate() end)
    assert.truthy(e.message:find("sensor_noise", 1, true), e.message)
  end)

  it("trials", function()
    local doc <close> = nb.ChampionDocument.load(H.data("runs/rs-male-p50-s1/champion.json"))
    local tc <close> = doc:trial()
    local g <close> = doc:genome()
    local m <close> = nb.Morphology.from_name("male-p50")
    assert.are.equal(0.0, tc.output_noise)
    tc.push_dv_mps = 0.0
    tc.push_trials = 1
    tc.push_reseed = 0
    local function run()
      local r <close> = nb.run_trial(g, m, tc, 0.0)
      return r.distance_m, r.fitness
    end
    local quiet = run()
    tc.output_noise = 0.02
    local a, f1 = run()
    local b = run()
    assert.are.equal(a, b)
    assert.are_not.equal(quiet, a)
    tc.push_seed = 2
    local _, f2 = run()
    tc.push_seed = 3
    local _, f3 = run()
    tc.push_seed = 1
    tc.push_trials = 3
    local d3, f = run()
    assert.are.equal((f1 + f2 + f3) / 3, f)
    assert.are.equal(a, d3)
  end)
end)
