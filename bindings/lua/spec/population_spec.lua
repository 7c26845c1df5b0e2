-- Population.from_genome (nb_pop_create_from_genome) through Lua: generation 0 is the genome and its
-- weight-mutated copies, the same seed gives the same run, a genome of the wrong shape is refused.
local H = require "helper"
local nb = require "neatbiped"

local function after_one_generation(cfg, g)
  local pop <close> = nb.Population.from_genome(cfg, 3, g)
  for i = 0, pop:size() - 1 do pop:set_fitness(i, 1.0 + 0.001 * pop:genome(i):num_conns() + 0.0001 * i) end
  pop:advance()
  return pop:to_json()
end

describe("a population from a genome", function()
  it("keeps the genome as individual 0 and mutates its copies' weights", function()
    local cfg <close> = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)
    cfg.pop_size = 10
    local g <close> = nb.Genome.minimal(cfg, 7)
    local pop <close> = nb.Population.from_genome(cfg, 3, g)
    assert.are.equal(10, pop:size())
    assert.are.equal(0, pop:generation())
    assert.is_true(pop:genome(0):to_json() == g:to_json())
    for i = 1, pop:size() - 1 do
      local h = pop:genome(i)
      assert.are.equal(g:num_conns(), h:num_conns())
      assert.is_false(h:to_json() == g:to_json(), "individual " .. i .. " is the genome unchanged")
    end
    assert.is_true(after_one_generation(cfg, g) == after_one_generation(cfg, g))
  end)

  it("refuses a genome of another shape, with the library's message", function()
    local cfg <close> = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)
    local other <close> = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS + 2, nb.NB_CONTROLLER_NUM_OUTPUTS)
    local g <close> = nb.Genome.minimal(cfg, 7)
    local e = H.error_of(nb.Population.from_genome, other, 1, g)
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("the genome has 11 inputs and 4 outputs", 1, true), e.message)
  end)
end)
