-- Shared by the specs: the repository (NB_ROOT), the build folder (NB_BUILD), the C programs.
local H = {}
H.root = os.getenv("NB_ROOT") or "."
H.build = os.getenv("NB_BUILD") or (H.root .. "/build")
H.ref = os.getenv("NB_REF") or (H.build .. "/tests/bindings/nbref")
package.path = H.root .. "/examples/lua/?.lua;" .. package.path

function H.data(rel) return H.root .. "/data/" .. rel end

-- stdout of a command (a list of words, quoted), asserting a zero exit status
function H.run(...)
  local words = {}
  for i, w in ipairs({...}) do words[i] = "'" .. tostring(w):gsub("'", "'\\''") .. "'" end
  local p = assert(io.popen(table.concat(words, " ")))
  local out = p:read("a")
  local ok, _, code = p:close()
  assert(ok, table.concat(words, " ") .. ": exit status " .. tostring(code))
  return (out:gsub("%s+$", ""))
end

function H.words(s)
  local t = {}
  for w in s:gmatch("%S+") do t[#t + 1] = w end
  return t
end

function H.read(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

function H.write(path, s)
  local f = assert(io.open(path, "wb"))
  f:write(s)
  f:close()
end

-- examples/lua/controller_loop.lua over 10,000 ticks (seed 7) of the champion at path gives nbref
-- ctrl's outputs (the hash of all 70,000 and the last 7 targets, exactly); returns the hash (Lua's
-- own assert: busted's is the specs', not this module's)
function H.host_loop_matches_c(path)
  local h, out = require("controller_loop").run(path, 10000, 7)
  local ref = H.words(H.run(H.ref, "ctrl", path, "10000", "7"))
  assert(ref[1] == string.format("%u", h), "hash of the 70,000 outputs: C " .. ref[1] .. ", Lua " .. string.format("%u", h))
  for i = 1, 7 do
    assert(tonumber(ref[i + 1]) == out[i], string.format("target %d: C %s, Lua %.17g", i - 1, ref[i + 1], out[i]))
  end
  return ref[1]
end

-- the error object a call raises (fails if it does not raise)
function H.error_of(f, ...)
  local ok, e = pcall(f, ...)
  assert(not ok, "no error raised")
  return e
end

return H
