-- The five scenarios of issue 15, each through its example in examples/lua/, against C.
local H = require "helper"
local nb = require "neatbiped"

local function bits(x) return string.unpack("<i8", string.pack("<d", x)) end

describe("a shipped champion", function()
  for _, name in ipairs({"male-p50", "female-p5"}) do
    it("replays as far as in C, bit for bit: " .. name, function()
      local path = H.data("champions/v6/" .. name .. ".json")
      local r = require("replay_champion").replay(path)
      local ref = H.words(H.run(H.ref, "replay", path))
      assert.are.equal(bits(tonumber(ref[1])), bits(r.distance_m))
      assert.are.equal(tonumber(ref[2]), r.fitness)
      assert.are.equal(math.tointeger(tonumber(ref[3])), r.ticks)
      -- the centre of mass's path: a point a second while the trial ran, NaN past it
      assert.are.equal(math.floor(r.duration_s + 1e-9), r.path_samples)
      assert.is_true(r:path_x(r.path_samples - 1) > 0.5 * r.distance_m)
      local past = r:path_x(r.path_samples)
      assert.is_true(past ~= past)
      local doc <close> = nb.ChampionDocument.load(path)
      assert.are.equal(doc:result().distance_m, r.distance_m)   -- the distance the file records
      local json = H.run(H.build .. "/bin/replay", path, "--json")
      local d = json:match('"distance_m":([-0-9.e+]+)')
      assert.are.equal(tonumber(d), tonumber(string.format("%.4g", r.distance_m)))
    end)
  end
end)

describe("XOR", function()
  it("evolves as the C program for the same seed", function()
    local gens, nodes, conns = require("evolve_xor").evolve(H.data("configs/xor.json"), 3, 300)
    assert.is_not_nil(gens, "not solved in 300 generations")
    local c = H.run(H.build .. "/bin/xor", "--seed", "3", "--json")
    assert.truthy(c:find('"solved":true', 1, true), c)
    assert.are.equal(tonumber(c:match('"generations":(%d+)')), gens)
    assert.are.equal(tonumber(c:match('"nodes":(%d+)')), nodes)
    assert.are.equal(tonumber(c:match('"conns":(%d+)')), conns)
  end)
end)

describe("a bad or truncated file", function()
  local bad_file = require "bad_file"
  local good = H.read(H.data("champions/v6/male-p50.json"))
  local dir = os.tmpname()
  os.remove(dir)

  it("raises an error naming the file (truncated)", function()
    local p = dir .. "-truncated.json"
    H.write(p, good:sub(1, #good // 2))
    local e = bad_file.load_error(p)
    os.remove(p)
    assert.are.equal("NB_ERR_PARSE", e.name)
    assert.are.equal(nb.NB_ERR_PARSE, e.status)
    assert.truthy(e.message:find(p, 1, true), e.message)
    assert.truthy(tostring(e):find("^NB_ERR_PARSE: "), tostring(e))
  end)

  it("raises an error naming the file and the field (bad value)", function()
    local p = dir .. "-bad.json"
    H.write(p, (good:gsub('"trial": {"duration_s":15,', '"trial": {"duration_s":"fifteen",')))
    local e = bad_file.load_error(p)
    os.remove(p)
    assert.are.equal("NB_ERR_SCHEMA", e.name)
    assert.truthy(e.message:find(p, 1, true) and e.message:find("duration_s", 1, true) and e.message:find("trial", 1, true), e.message)
  end)

  it("raises NB_ERR_IO naming a missing file", function()
    local e = bad_file.load_error(dir .. "-missing.json")
    assert.are.equal("NB_ERR_IO", e.name)
    assert.truthy(e.message:find("missing.json", 1, true), e.message)
  end)
end)

describe("a controller in a host loop", function()
  for _, name in ipairs({"female-p50", "male-p95"}) do
    it("gives C's outputs over 10,000 ticks: " .. name, function()
      local path = H.data("champions/v6/" .. name .. ".json")
      local h, out = require("controller_loop").run(path, 10000, 7)
      local ref = H.words(H.run(H.ref, "ctrl", path, "10000", "7"))
      assert.are.equal(ref[1], string.format("%u", h))
      for i = 1, 7 do assert.are.equal(tonumber(ref[i + 1]), out[i]) end
    end)
  end
end)

describe("10,000 objects", function()
  it("closed or collected leave the handles and memory flat", function()
    local gc = require "gc_stress"
    local cfg <close> = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)
    local m <close> = nb.Morphology.from_name("female-p50")
    local sc <close> = nb.ControllerScales.for_morph(m)
    local base = gc.settle()
    gc.round(10000, true, cfg, sc)
    assert.are.equal(base, nb.live_objects())          -- closed: freed at once
    gc.round(10000, false, cfg, sc)
    assert.are.equal(base, (gc.settle()))              -- dropped: __gc freed them
    -- memory: the live count proves every handle freed; resident memory is checked over closed
    -- rounds (after a dropped round's high-water mark): Lua's collector does not see the C memory
    -- behind a userdata, so when a dropped round's garbage goes (and how high the C heap peaks)
    -- depends on the Lua heap around it
    gc.round(10000, false, cfg, sc)
    local _, kb1 = gc.settle()
    local rss1 = gc.rss_kb()
    for _ = 1, 4 do gc.round(10000, true, cfg, sc) end
    local live, kb2 = gc.settle()
    local rss2 = gc.rss_kb()
    assert.are.equal(base, live)
    assert.is_true(kb2 - kb1 < 1024, "Lua memory grew by " .. (kb2 - kb1) .. " kB over 40,000 more rounds")
    if not os.getenv("NB_SANITIZED") then              -- ASan's quarantine keeps freed memory resident
      assert.is_true(rss2 - rss1 < 4 * 1024, "resident memory grew by " .. (rss2 - rss1) .. " kB over 40,000 more rounds")
    end
    for _ = 1, 2 do gc.round(10000, false, cfg, sc) end
    assert.are.equal(base, (gc.settle()))
  end)
end)
