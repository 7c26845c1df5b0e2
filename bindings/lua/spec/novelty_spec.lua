-- NoveltyArchive and novelty_blend_into (novelty.h): hand-computable values of the C definition, the
-- ring, the JSON round trip, and bad input raising with the archive unchanged.
local H = require "helper"
local nb = require "neatbiped"

local THREE = {0, 0, 3, 4, 6, 8}   -- (0, 0), (3, 4), (6, 8): 5 apart in a row

local function score(a, b, k) return a:score_into(b, k, #b // a:dims()) end
local function entry(a, i) return a:entry_into(i, a:dims()) end

-- the error a call raises: NB_ERR_INVALID_ARG with text in its message
local function invalid(text, f, ...)
  local e = H.error_of(f, ...)
  assert.are.equal("NB_ERR_INVALID_ARG", e.name)
  assert.are.equal(nb.NB_ERR_INVALID_ARG, e.status)
  assert.truthy(e.message:find(text, 1, true), e.message)
end

describe("NoveltyArchive", function()
  it("scores and adds by the definition", function()
    local a <close> = nb.NoveltyArchive(2, 10)
    assert.are.same({2, 10, 0}, {a:dims(), a:capacity(), a:size()})
    assert.are.same({5, 5, 5}, score(a, THREE, 1))
    assert.are.same({7.5, 5, 7.5}, score(a, THREE, 2))
    assert.are.same({0}, score(a, {1, 2}, 1))                 -- no neighbour
    assert.are.same({}, score(a, {}, 1))
    local out = {9, 9, 9}
    assert.are.equal(out, a:score_into(THREE, 1, out))        -- the caller's table, filled
    assert.are.same({5, 5, 5}, out)
    assert.are.equal(0, a:size())

    a:add(THREE, score(a, THREE, 1), 1)                        -- equal novelties: the lowest index
    assert.are.equal(1, a:size())
    assert.are.same({0, 0}, entry(a, 0))
    assert.are.same({0, 5, 5}, score(a, THREE, 1))
    assert.are.same({2.5, 5, 7.5}, score(a, THREE, 2))
    a:add(THREE, {1, 3, 3}, 2)                                 -- the two most novel, index 1 first
    assert.are.same({3, 4}, entry(a, 1))
    assert.are.same({6, 8}, entry(a, 2))

    local ring <close> = nb.NoveltyArchive(1, 2)               -- full: the oldest goes
    for _, v in ipairs({1, 2, 3}) do ring:add({v}, {0}, 1) end
    assert.are.same({2, {2}, {3}}, {ring:size(), entry(ring, 0), entry(ring, 1)})
  end)

  it("blends by the formula", function()
    local out = nb.novelty_blend_into({1, 2, 3}, {0, 10, 5}, 0.25, 0.1, 3)
    for i, want in ipairs({0.1, 0.725, 0.975}) do assert.is_true(math.abs(out[i] - want) < 1e-15, tostring(out[i])) end
    assert.are.same({0.01, 0.01}, nb.novelty_blend_into({2, 2}, {4, 4}, 0.5, 0.01, 2))   -- all equal: base
    assert.are.same({1, 0}, nb.novelty_blend_into({0, 1}, {1, 0}, 1, 0, 2))              -- novelty alone
  end)

  it("round-trips through JSON", function()
    local a <close> = nb.NoveltyArchive(2, 3)
    a:add({0.1, 1 / 3, -2.5e-300, 7}, {1, 2}, 2)
    local text = a:to_json()
    local b <close> = nb.NoveltyArchive.from_json(text)
    assert.are.same({2, 3, 2}, {b:dims(), b:capacity(), b:size()})
    assert.are.same({-2.5e-300, 7}, entry(b, 0))              -- the same bits
    assert.are.same({0.1, 1 / 3}, entry(b, 1))
    assert.are.equal(text, b:to_json())
  end)

  it("raises on bad input and leaves the archive unchanged", function()
    collectgarbage("collect")
    local base = nb.live_objects()
    local a = nb.NoveltyArchive(2, 4)
    a:add(THREE, {3, 2, 1}, 1)
    local before = a:to_json()
    local nan, inf = 0 / 0, math.huge
    invalid("index 1 outside [0, 1)", entry, a, 1)
    invalid("index -1", entry, a, -1)
    invalid("3 values given, 2 needed", a.entry_into, a, 0, 3)
    invalid("5 behaviour values given, not a multiple of the archive's dims 2", a.score_into, a, {1, 2, 3, 4, 5}, 1, 2)
    invalid("2 values given, 3 needed", a.score_into, a, THREE, 1, 2)
    invalid("k = 0", score, a, THREE, 0)
    invalid("not finite", score, a, {0, nan}, 1)
    invalid("element 2 of the table is not a number", score, a, {0, "x"}, 1)
    invalid("3 behaviour values given, not a multiple", a.add, a, {1, 2, 3}, {1}, 1)
    invalid("2 novelty values given for 3 behaviours", a.add, a, THREE, {1, 2}, 1)
    invalid("count 4", a.add, a, THREE, {1, 2, 3}, 4)
    invalid("behaviour 1, value 1 is not finite (inf)", a.add, a, {0, 0, 1, inf}, {1, 2}, 1)
    invalid("novelty 1 is not finite", a.add, a, THREE, {1, nan, 3}, 1)
    invalid("dims 0", nb.NoveltyArchive, 0, 4)
    invalid("NoveltyArchive.from_json", nb.NoveltyArchive.from_json, nil)
    invalid("3 fitness values and 2 novelty values", nb.novelty_blend_into, {1, 2, 3}, {1, 2}, 0.5, 0, 3)
    invalid("weight 1.5", nb.novelty_blend_into, {1}, {1}, 1.5, 0, 1)
    assert.is_false(pcall(a.score_into, a, nil, 1, 0))         -- nil vectors: SWIG's argument check
    assert.is_false(pcall(a.add, a, THREE, nil, 1))
    assert.is_false(pcall(nb.novelty_blend_into, nil, {}, 0.5, 0, 0))
    assert.are.equal(before, a:to_json())
    local e = H.error_of(nb.NoveltyArchive.from_json, '{"dims": 2, "capacity": 1, "archive": [[1, 2], [3, 4]]}')
    assert.are.equal("NB_ERR_SCHEMA", e.name)
    assert.truthy(e.message:find('"archive" holds 2 behaviours, above its "capacity" 1', 1, true), e.message)
    assert.are.equal("NB_ERR_PARSE", H.error_of(nb.NoveltyArchive.from_json, "{").name)

    assert.are.equal(base + 1, nb.live_objects())
    a:close()
    a:close()
    assert.are.equal(base, nb.live_objects())
    assert.is_false(pcall(a.size, a))
  end)
end)
