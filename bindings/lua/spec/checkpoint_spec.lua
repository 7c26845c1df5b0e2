-- The run checkpoint (issue 20) through Lua: a generation run and advanced from evolve's
-- DIR/checkpoint.json equals what `evolve --resume` writes, bit for bit.
local H = require "helper"
local nb = require "neatbiped"

local function bits(x) return string.unpack("<i8", string.pack("<d", x)) end

local base = os.tmpname()
os.remove(base)
local run, run2 = base .. "-run", base .. "-run2"
local evolve = H.build .. "/bin/evolve"

-- what evolve does for a generation: trials at the schedule's harness, stagnation reset while it changes, advance
local function one_generation(pop, morph, trial)
  local gen = pop:generation()
  local h = nb.harness_strength(gen, trial.harness_gens)
  local fit = pop:run_trials_into(morph, trial, h, 1, pop:size())
  if gen > 0 and h ~= nb.harness_strength(gen - 1, trial.harness_gens) then pop:reset_stagnation() end
  pop:advance()
  return fit
end

describe("a run checkpoint", function()
  setup(function()
    H.run(evolve, "--pop", "16", "--gens", "2", "--threads", "1", "--quiet", "--out", run)
    H.run("cp", "-r", run, run2)
    H.run(evolve, "--resume", "--gens", "3", "--threads", "1", "--quiet", "--out", run2)
  end)
  teardown(function() H.run("rm", "-rf", run, run2) end)

  it("resumed here for one generation equals evolve --resume, bit for bit", function()
    local ck <close> = nb.Checkpoint.load(run .. "/checkpoint.json")
    local pop, morph, trial = ck:population(), ck:morphology(), ck:trial()
    assert.are.equal("female-p50", ck:morph_name())
    assert.are.equal(2, pop:generation())
    local fit = one_generation(pop, morph, trial)
    assert.are.equal(16, #fit)
    local ref <close> = nb.Checkpoint.load(run2 .. "/checkpoint.json")
    local rpop = ref:population()
    assert.are.equal(3, rpop:generation())
    assert.are.equal(rpop:generation(), pop:generation())
    assert.is_true(rpop:to_json() == pop:to_json(), "the population differs from evolve's")
    assert.are.equal(bits(rpop:best_fitness()), bits(pop:best_fitness()))
    local mine = base .. "-mine.json"
    ck:save(mine)
    local back <close> = nb.Checkpoint.load(mine)
    os.remove(mine)
    assert.is_true(back:population():to_json() == rpop:to_json(), "what the checkpoint saved")
  end)

  it("reads the run state and saves the same bytes", function()
    local text = H.read(run .. "/checkpoint.json")
    local ck <close> = nb.Checkpoint.load(run .. "/checkpoint.json")
    local rs = ck:run_state()
    assert.are.equal(1, rs.seed)
    assert.are.equal(2, rs.gens)
    assert.are.equal(1, rs.checkpoint_every)
    assert.are.equal(34, rs.evaluations)
    assert.are.equal(15, ck:trial().duration_s)
    assert.truthy(ck:command():find("--pop 16 --gens 2", 1, true), ck:command())
    local again = base .. "-again.json"
    ck:save(again)
    local saved = H.read(again)
    os.remove(again)
    assert.is_true(saved == text, "saving changed the bytes")
    assert.is_true(nb.Checkpoint.from_json(ck:to_json()):to_json() == ck:to_json())
    rs.gens = 0
    local e = H.error_of(ck.set_run_state, ck, rs)
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("gens", 1, true), e.message)
  end)

  it("stays alive for its population view, which stays for its genome views", function()
    collectgarbage()
    collectgarbage()
    local base_n = nb.live_objects()
    local ck = nb.Checkpoint.load(run .. "/checkpoint.json")
    local pop = ck:population()
    local g = pop:genome(5)
    local json = pop:to_json()
    ck:close()                                   -- the C checkpoint stays for its view
    assert.is_true(ck:is_closed())
    assert.has_error(function() ck:morph_name() end)
    ck = nil
    collectgarbage()
    collectgarbage()
    assert.is_true(pop:to_json() == json)
    pop:close()
    pop = nil
    collectgarbage()
    collectgarbage()
    assert.is_true(g:num_nodes() > 0)
    assert.are.equal(base_n + 3, nb.live_objects())
    g:close()                                    -- the last child: all three go
    assert.are.equal(base_n, nb.live_objects())
  end)

  it("gives an error naming the file and the field for a bad file", function()
    local text = H.read(run .. "/checkpoint.json")
    local p = base .. "-truncated.json"
    H.write(p, text:sub(1, #text // 2))
    local e = H.error_of(nb.Checkpoint.load, p)
    os.remove(p)
    assert.are.equal("NB_ERR_PARSE", e.name)
    assert.truthy(e.message:find(p, 1, true), e.message)
    assert.truthy(text:find('"gens":2,', 1, true))
    p = base .. "-bad.json"
    H.write(p, (text:gsub('"gens":2,', '"gens":"two",')))
    e = H.error_of(nb.Checkpoint.load, p)
    os.remove(p)
    assert.are.equal("NB_ERR_SCHEMA", e.name)
    assert.truthy(e.message:find(p, 1, true) and e.message:find("gens", 1, true), e.message)
    e = H.error_of(nb.Checkpoint.load, base .. "-missing.json")
    assert.are.equal("NB_ERR_IO", e.name)
  end)
end)
