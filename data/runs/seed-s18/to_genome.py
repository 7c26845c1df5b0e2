"""to_genome.py (session 18; issue 13; a measurement tool, not part of the library).
usage: python3 to_genome.py WEIGHTS.npy TEMPLATE.json OUT.json
Writes dg_gated.py's phase-gated minimal network (PGATE=1, GATED=2..10,13..17: 33 columns, 0 bias, 1 side bias,
2-17 the 16 ungated inputs, 18-31 the gate times each continuous input, 32 the gate) as a genome in the library's
gated layout (trial.gated_inputs 1: node 18 is the gate, 19-32 the products, controller.c gate_inputs), no hidden
neurons, into TEMPLATE (a champion file of a 31-input, 6-output run: its trial and the initial connections'
markers are NEAT's for that shape), as a champion file the library replays."""
import sys, json
import numpy as np
W = np.load(sys.argv[1], allow_pickle=True)
D = json.load(open(sys.argv[2])); G = D['genome']
assert W.shape == (33, 6), W.shape
assert G['num_inputs'] == 31 and G['num_outputs'] == 6
def col(node):   # the dg column of genome node `node`
    if node < 18: return node
    if node == 18: return 32
    return node - 1
outs = [n['marker'] for n in G['nodes'] if n['kind'] == 'output']
G['nodes'] = [n for n in G['nodes'] if n['kind'] != 'hidden']
conns = [{'marker': (o - 33) * 33 + i, 'from': i, 'to': o, 'weight': float(W[col(i), outs.index(o)]), 'born': 0}
         for o in outs for i in range(33)]   # the initial genome's markers: (output - 33) * 33 + source
assert len(conns) == 33 * 6, len(conns)
G['conns'] = sorted(conns, key=lambda c: c['marker'])
D['provenance'] = {'command': ' '.join(sys.argv), 'seed': '0', 'generation': 0, 'wall_time_s': 0, 'evaluations': 0,
                   'morph': D['provenance']['morph'], 'library': D['provenance']['library'], 'build': D['provenance']['build']}
D.pop('result', None)
json.dump(D, open(sys.argv[3], 'w'), indent=1)
