-- Session 15's recorded settings from Lua: trial.push_reseed with TrialConfig:for_generation (each
-- generation's own pushes, seed push_seed + g * push_trials, a copy; refused without pushes or for a
-- negative generation, naming the field) and biped.ankle_offset_range (default 1, refused outside (0, 1]).
local H = require "helper"
local nb = require "neatbiped"

describe("push_reseed and ankle_offset_range", function()
  it("for_generation", function()
    local tc <close> = nb.TrialConfig()
    assert.are.equal(0, tc.push_reseed)
    tc.push_dv_mps = 0.01
    tc.push_seed = 7
    tc.push_trials = 3
    local same <close> = tc:for_generation(5)
    assert.are.equal(7, same.push_seed)
    tc.push_reseed = 1
    local g5 <close> = tc:for_generation(5)
    assert.are.equal(22, g5.push_seed)
    assert.are.equal(1, g5.push_reseed)
    assert.are.equal(7, tc.push_seed)
    local e = H.error_of(function() return tc:for_generation(-1) end)
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("generation -1", 1, true), e.message)
    tc.push_dv_mps = 0
    e = H.error_of(function() return tc:for_generation(0) end)
    assert.truthy(e.message:find("push_reseed = 1", 1, true), e.message)
  end)

  it("for_judge", function()   -- session 17: trial.judge_trials, judge_candidates
    local tc <close> = nb.TrialConfig()
    assert.are.equal(0, tc.judge_trials)
    assert.are.equal(1, tc.judge_candidates)
    tc.output_noise = 0.01
    tc.push_trials = 3
    tc.judge_trials = 20
    tc.judge_candidates = 4
    local j <close> = tc:for_judge()
    assert.are.equal(20, j.push_trials)
    assert.are.equal(4, j.judge_candidates)
    assert.are.equal(3, tc.push_trials)
    tc.output_noise = 0
    local e = H.error_of(function() return tc:for_judge() end)
    assert.truthy(e.message:find("judge_trials = 20", 1, true), e.message)
  end)

  it("a champion's judged fitness", function()   -- session 17: NaN for a file without it
    local doc <close> = nb.ChampionDocument.load(H.data("runs/nz-male-p50-s1/champion.json"))
    local r <close> = doc:result()
    assert.is_true(r.fitness ~= r.fitness)
    assert.is_true(r.fitness_in_generation > 0)
  end)

  it("ankle_offset_range", function()
    local tc <close> = nb.TrialConfig()
    assert.are.equal(1.0, tc.biped.ankle_offset_range)
    local b = tc.biped
    b.ankle_offset_range = 0.5
    tc.biped = b
    tc:validate()
    assert.are.equal(0.5, tc.biped.ankle_offset_range)
    b.ankle_offset_range = 1.5
    tc.biped = b
    local e = H.error_of(function() tc:validate() end)
    assert.truthy(e.message:find("ankle_offset_range", 1, true), e.message)
  end)
end)
