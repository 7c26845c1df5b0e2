-- The vestibular sense (issue 13, trial.vestibular) from Lua: a 14-input champion's controller (16
-- with the clock and phase resetting) stepped on 19 sensor values (the waist's roll, pitch and yaw
-- last) gives C's outputs (tests/bindings/nbref.c); the 16-value form is still accepted (the angles
-- 0), other lengths are refused naming theirs; controller_inputs_for / controller_inputs_layout.
local H = require "helper"
local nb = require "neatbiped"

describe("the vestibular sense", function()
  it("14- and 16-input champions give C's outputs over 10,000 ticks", function()
    local plain, clocked = os.tmpname(), os.tmpname()
    H.run(H.ref, "vestchamp", plain)                 -- 14 inputs, trial vestibular 1
    H.run(H.ref, "vestchamp", clocked, "1")          -- 16: also clock_hz 0.9, clock_reset 1
    for path, n in pairs({[plain] = 14, [clocked] = 16}) do
      local doc <close> = nb.ChampionDocument.load(path)
      local tc <close> = doc:trial()
      local g <close> = doc:genome()
      local ctrl <close> = nb.Controller(g)
      assert.are.equal(1, tc.vestibular)
      assert.are.equal(n, ctrl:num_inputs())
    end
    local a, b = H.host_loop_matches_c(plain), H.host_loop_matches_c(clocked)
    os.remove(plain)
    os.remove(clocked)
    assert.are_not.equal(a, b)
  end)

  it("takes 19 values or 16 (the angles 0) and refuses other lengths, naming them", function()
    local path = os.tmpname()
    H.run(H.ref, "vestchamp", path)
    local loop = require "controller_loop"
    local doc <close> = nb.ChampionDocument.load(path)
    local g <close> = doc:genome()
    local m <close> = nb.Morphology.from_name("female-p50")
    local sc <close> = nb.ControllerScales.for_morph(m)
    local ctrl <close> = nb.Controller(g)
    local full <close> = nb.ControllerState(ctrl, sc)
    local sixteen <close> = nb.ControllerState(ctrl, sc)
    local zeros <close> = nb.ControllerState(ctrl, sc)
    os.remove(path)
    local s, x, differs = {}, 3, 0
    for _ = 1, 200 do
      x = loop.sensors(x, s, nb.NB_SENSOR_COUNT)
      local s16, s0 = table.move(s, 1, 16, 1, {}), table.move(s, 1, 19, 1, {})
      s0[17], s0[18], s0[19] = 0.0, 0.0, 0.0
      local a, b, z = full:step(s), sixteen:step(s16), zeros:step(s0)
      local same = true
      for i = 1, 7 do
        assert.are.equal(z[i], b[i])                  -- 16 values: 19 with the angles 0
        same = same and a[i] == b[i]
      end
      if not same then differs = differs + 1 end
    end
    assert.is_true(differs > 150, differs .. " of 200 ticks")   -- the angles drive the targets
    local e = H.error_of(full.step, full, table.move(s, 1, 17, 1, {}))
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("17 values given, 19 needed (or 16 without", 1, true), e.message)
  end)

  it("the sensor vector has the waist's angles last", function()
    assert.are.equal(19, nb.NB_SENSOR_COUNT)
    assert.are.equal(16, nb.NB_SENSOR_COUNT_NO_ANGLES)
    assert.are.equal("com_vel_y", nb.sensor_name(15))
    assert.are.equal("waist_roll", nb.sensor_name(16))
    assert.are.equal("waist_yaw", nb.sensor_name(18))
    local m <close> = nb.Morphology.from_name("female-p50")
    local b <close> = nb.Biped(m)
    local s = b:sensors()
    assert.are.equal(19, #s)
    assert.are.same({0.0, 0.0, 0.0}, {s[17], s[18], s[19]})   -- standing
  end)

  it("a push changes the centre of mass's velocity by impulse / mass", function()
    local m <close> = nb.Morphology.from_name("female-p50")
    local b <close> = nb.Biped(m)
    local spec <close> = m:body_spec()
    local _, v0 = b:com()
    b:push(nb.NB_SEG_TRUNK, 30.0, -12.0, 0.0)
    local _, v1 = b:com()
    assert.is_true(math.abs(v1[1] - v0[1] - 30.0 / spec.total_mass) < 1e-12)
    assert.is_true(math.abs(v1[2] - v0[2] + 12.0 / spec.total_mass) < 1e-12)
    local h = b:state_hash()
    local e = H.error_of(b.push, b, 8, 1.0, 0.0, 0.0)
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("segment 8", 1, true), e.message)
    e = H.error_of(b.push, b, nb.NB_SEG_TRUNK, 0 / 0, 0.0, 0.0)
    assert.truthy(e.message:find("finite", 1, true), e.message)
    assert.are.equal(h, b:state_hash())   -- the refused pushes changed nothing
  end)

  it("controller_inputs_for_gated (session 17)", function()
    assert.are.equal(25, nb.controller_inputs_for_gated(1, 0, 1))
    assert.are.equal(31, nb.controller_inputs_for_gated(1, 1, 1))
    assert.are.equal(16, nb.controller_inputs_for_gated(1, 1, 0))
    local e = H.error_of(function() return nb.controller_inputs_for_gated(0, 1, 1) end)
    assert.truthy(e.message:find("gated = 1", 1, true), e.message)
    e = H.error_of(function() return nb.controller_inputs_layout(31) end)
    assert.truthy(e.message:find("31 inputs has gated inputs", 1, true), e.message)
    local clock, vestibular, gated = nb.controller_inputs_layout_gated(25)
    assert.is_true(clock and not vestibular and gated)
    clock, vestibular, gated = nb.controller_inputs_layout_gated(16)
    assert.is_true(clock and vestibular and not gated)
  end)

  it("controller_inputs_for and controller_inputs_layout", function()
    assert.are.equal(3, nb.NB_CONTROLLER_NUM_VESTIBULAR_INPUTS)
    assert.are.equal(16, nb.NB_CONTROLLER_MAX_INPUTS)
    assert.are.same({11, 13, 14, 16}, {nb.controller_inputs_for(0, 0), nb.controller_inputs_for(1, 0),
                                       nb.controller_inputs_for(0, 1), nb.controller_inputs_for(1, 1)})
    for _, n in ipairs({11, 13, 14, 16}) do
      local clock, vestibular = nb.controller_inputs_layout(n)
      assert.are.equal("boolean", type(clock))
      assert.are.equal(n, nb.controller_inputs_for(clock and 1 or 0, vestibular and 1 or 0))
    end
    local clock, vestibular = nb.controller_inputs_layout(14)
    assert.is_false(clock)
    assert.is_true(vestibular)
    local e = H.error_of(nb.controller_inputs_for, 2, 0)
    assert.are.equal("NB_ERR_INVALID_ARG", e.name)
    assert.truthy(e.message:find("clock = 2, vestibular = 0", 1, true), e.message)
    e = H.error_of(nb.controller_inputs_layout, 15)
    assert.truthy(e.message:find("not 15", 1, true), e.message)
  end)
end)
