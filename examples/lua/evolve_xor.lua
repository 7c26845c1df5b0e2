-- NEAT on XOR with the fitness computed in Lua, evaluated as examples/xor.c does (each pattern from
-- a reset state, inputs held for 6 cycles, fitness (4 - sum|error|)^2): the same seed gives
-- build/bin/xor's run.   lua5.4 examples/lua/evolve_xor.lua data/configs/xor.json 3
local nb = require "neatbiped"
local M = {}
local X = {{0, 0}, {0, 1}, {1, 0}, {1, 1}}
local Y = {0, 1, 1, 0}

function M.fitness(g)
  local net <close> = nb.Network(g)
  local st <close> = nb.NetworkState(net)
  local out, err, ok = {0}, 0.0, true
  for p = 1, 4 do
    st:reset()
    st:run_into(X[p], 6, out)                      -- fills (and returns) out
    err = err + math.abs(out[1] - Y[p])
    ok = ok and ((out[1] > 0.5) == (Y[p] > 0.5))
  end
  return (4.0 - err) * (4.0 - err), ok
end

-- generations to the first solver, its nodes and conns; nil if unsolved in max_gens
function M.evolve(config_path, seed, max_gens)
  local cfg <close> = nb.NeatConfig(2, 1)
  cfg:update_file(config_path)
  local pop <close> = nb.Population(cfg, seed)
  for gen = 0, max_gens - 1 do
    local winner
    for i = 0, pop:size() - 1 do
      local g <close> = pop:genome(i)
      local f, ok = M.fitness(g)
      pop:set_fitness(i, f)
      if ok and not winner then winner = {gen + 1, g:num_nodes(), g:num_conns()} end
    end
    if winner then return table.unpack(winner) end
    pop:advance()
  end
end

if not pcall(debug.getlocal, 4, 1) then
  local seed = math.tointeger(tonumber(arg[2] or "1"))
  local gens, nodes, conns = M.evolve(arg[1] or "data/configs/xor.json", seed, 300)
  if gens then
    print(string.format('{"seed":%d,"solved":true,"generations":%d,"nodes":%d,"conns":%d}', seed, gens, nodes, conns))
  else
    print(string.format('{"seed":%d,"solved":false}', seed))
  end
end
return M
