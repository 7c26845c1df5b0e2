"""to_pop.py (session 18; issue 13; a measurement tool, not part of the library).
usage: python3 to_pop.py TEMPLATE_CHECKPOINT.json SEED_CHAMPION.json OUT_DIR SIGMA PROB SEED [POP [NEAT_FIELD=VALUE,...]]
Writes OUT_DIR/checkpoint.json: TEMPLATE's checkpoint (its NEAT settings, trial, random state and markers) with its
population replaced by SEED's genome (a 31-input, 6-output genome without hidden neurons, to_genome.py) and
POP - 1 copies (POP: the template's pop_size unless given, and written into its NEAT settings) of it with each weight perturbed, with probability PROB, by a normal of sd SIGMA (numpy seed
SEED), all in one species represented by SEED's genome, generation 1, unevaluated. `evolve --from OUT_DIR` then
evolves from there under the trial of its --config (and the NEAT settings written here:
the fitted network is fragile, a weight perturbation of sd 0.1 on a fifth of its weights fells most copies within 5 s,
so a fine-tuning run wants weight_perturb_sigma ~0.03 and no weight replacement): a population started near the scripted walker's imitation
instead of from random weights."""
import sys, json
import numpy as np
tpl, seedf, out, sigma, prob, rs = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
C = json.load(open(tpl)); P = C['population']; S = json.load(open(seedf))['genome']
assert S['num_inputs'] == P['config']['num_inputs'] and S['num_outputs'] == P['config']['num_outputs']
assert all(n['kind'] != 'hidden' for n in S['nodes'])
R = np.random.RandomState(rs)
if len(sys.argv) > 7: P['config']['pop_size'] = int(sys.argv[7])
for kv in (sys.argv[8].split(',') if len(sys.argv) > 8 else []):
    k, v = kv.split('='); assert k in P['config'], k; P['config'][k] = type(P['config'][k])(float(v)) if not isinstance(P['config'][k], bool) else bool(int(v))
n = P['config']['pop_size']; wmax = P['config']['weight_max']
gs = [S]
for i in range(1, n):
    g = json.loads(json.dumps(S))
    for c in g['conns']:
        if R.rand() < prob: c['weight'] = float(np.clip(c['weight'] + R.normal(0, sigma), -wmax, wmax))
    gs.append(g)
P['genomes'] = gs; P['fitness'] = [None] * n; P['species_of'] = [0] * n
P['species'] = [{'id': 0, 'created': 0, 'best_fitness': 0.0, 'last_improved': 0, 'rep': S}]
P['next_species_id'] = 1; P['generation'] = 1; P['best'] = S; P['best_fitness'] = 0.0
P['next_node_marker'] = max(P['next_node_marker'], max(x['marker'] for x in S['nodes']) + 1)
P['next_conn_marker'] = max(P['next_conn_marker'], max(x['marker'] for x in S['conns']) + 1)
st = P['stats']; st.update({'generation': 0, 'best_fitness': 0.0, 'mean_fitness': 0.0, 'num_species': 1, 'mean_nodes': len(S['nodes']),
                            'mean_conns': len(S['conns']), 'champion': 0})
C['evolve'].update({'champion_generation': 0, 'champion_distance_m': 0.0, 'champion_duration_s': 0.0, 'champion_fitness_in_generation': 0.0,
                   'champion_fitness': 0.0, 'wall_time_s': 0.0, 'evaluations': 0})
C['evolve']['command'] = 'to_pop.py ' + ' '.join(sys.argv[1:])
import os
os.makedirs(out, exist_ok=True); json.dump(C, open(os.path.join(out, 'checkpoint.json'), 'w'))
