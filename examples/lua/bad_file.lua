-- A bad or truncated file: the Lua error is a table {status, name, message}; the message names
-- the file and the field.   lua5.4 examples/lua/bad_file.lua broken.json
local nb = require "neatbiped"
local M = {}

-- the error loading path raises (nil if it loads)
function M.load_error(path)
  local ok, err = pcall(nb.ChampionDocument.load, path)
  if ok then err:close() return nil end
  return err
end

if not pcall(debug.getlocal, 4, 1) then
  local e = M.load_error(arg[1])
  if not e then print(arg[1] .. ": loads") os.exit(0) end
  print(string.format("%s (%d): %s", e.name, e.status, e.message))
  os.exit(1)
end
return M
