-- Handles, errors and vectors: __close and :close() free once, children keep parents, errors carry the status.
local H = require "helper"
local nb = require "neatbiped"

local function bipedcfg() return nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS) end

describe("handles", function()
  it("close once, and a closed handle raises", function()
    collectgarbage("collect")
    local base = nb.live_objects()
    local cfg = bipedcfg()
    local g = nb.Genome.minimal(cfg, 1)
    assert.are.equal(base + 1, nb.live_objects())
    g:close()
    g:close()
    assert.is_true(g:is_closed())
    assert.are.equal(base, nb.live_objects())
    local ok, e = pcall(g.num_nodes, g)
    assert.is_false(ok)
    assert.truthy(tostring(e):find("closed"), tostring(e))
    do local x <close> = nb.Genome.minimal(cfg, 2) assert.are.equal(base + 1, nb.live_objects()) end
    assert.are.equal(base, nb.live_objects())
    collectgarbage("collect")                          -- __gc after close frees nothing twice
    assert.are.equal(base, nb.live_objects())
  end)

  it("a child keeps its parent alive", function()
    collectgarbage("collect")
    local base = nb.live_objects()
    local cfg = bipedcfg()
    cfg.pop_size = 10
    local pop = nb.Population(cfg, 1)
    local view = pop:genome(3)
    local nodes = view:num_nodes()
    pop:close()                                        -- deferred: the view still needs it
    assert.is_false(pcall(pop.size, pop))
    assert.are.equal(nodes, view:num_nodes())
    assert.are.equal(base + 2, nb.live_objects())
    view:close()
    assert.are.equal(base, nb.live_objects())

    local view2 = nb.Population(cfg, 2):genome(0)     -- the population is only reachable through its view
    collectgarbage("collect")
    assert.are.equal(base + 2, nb.live_objects())
    assert.is_true(view2:num_nodes() > 0)
    view2 = nil
    collectgarbage("collect")
    collectgarbage("collect")
    assert.are.equal(base, nb.live_objects())

    local tc = nb.TrialConfig()
    local bc = tc.biped
    tc:close()
    bc.pd_gain = 21
    assert.are.equal(21, bc.pd_gain)
  end)
end)

describe("errors", function()
  it("carry the status, its name and the message", function()
    for s = nb.NB_ERR_INVALID_ARG, nb.NB_ERR_INTERNAL do
      local e = H.error_of(nb.raise_status, s, "boom " .. s)
      assert.are.equal(s, e.status)
      assert.truthy(e.name:find("^NB_ERR_"), e.name)
      assert.are.equal("boom " .. s, e.message)
    end
    local e = H.error_of(nb.Morphology.from_name, "femail-p50")
    assert.are.equal("NB_ERR_NOT_FOUND", e.name)
    assert.truthy(e.message:find("femail-p50", 1, true))
  end)
end)

describe("vectors", function()
  it("are tables, checked for length and finiteness", function()
    local cfg <close> = bipedcfg()
    local g <close> = nb.Genome.minimal(cfg, 1)
    local c <close> = nb.Controller(g)
    local m <close> = nb.Morphology.from_name("female-p50")
    local sc <close> = nb.ControllerScales.for_morph(m)
    local st <close> = nb.ControllerState(c, sc)
    local s = {}
    for i = 1, 16 do s[i] = 0.0 end
    local out = st:step(s)
    assert.are.equal(7, #out)
    assert.are.equal("number", math.type(out[1]) and "number")
    local e = H.error_of(st.step, st, {1, 2, 3})
    assert.truthy(e.message:find("3 values given, 19 needed (or 16 without", 1, true), e.message)
    s[4] = 0 / 0
    assert.are.equal("NB_ERR_INVALID_ARG", H.error_of(st.step, st, s).name)
    local net <close> = nb.Network(g)
    local ns <close> = nb.NetworkState(net)
    local buf = {0, 0, 0, 0}
    local inp = {}
    for i = 1, 11 do inp[i] = 0.1 end
    assert.are.equal(buf, ns:step_into(inp, buf))      -- the caller's table, filled
    assert.are.equal(4, #ns:step_into(inp, 4))         -- or a new one of that length
  end)
end)

describe("tables of handles and counts", function()
  it("pool motif results, draw replays, read uint64 counts", function()
    local cfg <close> = bipedcfg()
    local g <close> = nb.Genome.minimal(cfg, 1)
    local d <close> = nb.Digraph.from_genome(g)
    local mc <close> = nb.MotifConfig()
    mc.size = 3
    mc.num_random = 4
    local a <close> = nb.motif_analyze(d, mc)
    local pool <close> = nb.motif_pool({a, a})
    assert.are.equal(4, pool:num_random())             -- random network r of the pool: the sum of each one's r
    local one, two = a:real_counts_into(a:num_motifs()), pool:real_counts_into(a:num_motifs())
    for i = 1, #one do assert.are.equal(2 * one[i], two[i]) end
    assert.are.equal("integer", math.type(one[1]))
    assert.truthy(tostring(H.error_of(nb.motif_pool, {a, false})):find("element 2 is not", 1, true))
    local edges = d:edges_into(2 * d:num_edges())
    local e <close> = nb.Digraph(d:num_nodes(), edges)
    assert.are.equal(d:num_edges(), e:num_edges())

    local m <close> = nb.Morphology.from_name("female-p50")
    local tc <close> = nb.TrialConfig()
    tc.duration_s = 0.5
    local r <close> = nb.Replay.run(g, m, tc, 0.0, "minimal")
    assert.is_true(r:num_frames() > 2)
    assert.truthy(nb.replays_to_html({r, r}):find("minimal", 1, true))
  end)
end)
