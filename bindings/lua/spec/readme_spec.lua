-- The Lua code blocks of README.md and bindings/lua/README.md run as written (from the repository root).
local H = require "helper"

local function blocks(path)
  local t = {}
  for code in H.read(H.root .. "/" .. path):gmatch("```lua\n(.-)```") do t[#t + 1] = code end
  return t
end

describe("README code", function()
  for _, path in ipairs({"README.md", "bindings/lua/README.md"}) do
    it("runs: " .. path, function()
      local b = blocks(path)
      assert.are.equal(1, #b)
      local tmp = os.tmpname()
      H.write(tmp, b[1])
      local out = H.run("sh", "-c", 'cd "$1" && exec lua5.4 "$2"', "sh", H.root, tmp)
      os.remove(tmp)
      assert.truthy(out:find("^3%.8219661308"), out)   -- print gives 14 digits
    end)
  end
end)
