"""neatbiped — Python bindings of libneatbiped (NEAT recurrent controllers for 3D bipedal walking,
after Allen & Faloutsos, "Complex Networks of Simple Neurons for Bipedal Locomotion").

Classes: Genome, NeatConfig, Population, Network, NetworkState, Morphology, BodySpec, BipedConfig,
Biped, Controller, ControllerScales, ControllerState, TrialConfig, Trial, TrialResult; network motif
analysis: Digraph, MotifConfig, MotifClass, MotifResult, MotifStat; the replay viewer: Replay, replay_html,
write_replays_html; novelty search: NoveltyArchive, novelty_blend; functions run_trial, load_champion, controller_inputs, controller_inputs_for,
controller_inputs_layout, harness_strength,
motif_analyze, motif_pool, motif_class, motif_classes. Every C
error status raises a subclass of NeatBipedError (see neatbiped._errors) whose text is the
library's message.

Idiom: argument-free getters are properties (``pop.generation``, ``len(pop)``, ``genome.num_nodes``,
``net.num_inputs``, ``biped.time``, ``biped.sensors``, ``trial.result``, ``graph.num_edges``, ...);
calls that take arguments, copy, compute or may fail are methods (``pop.stats()``,
``pop.config()``, ``biped.state_hash()``, ``morph.body_spec()``, ``graph.census(3)``).

Ownership: every object owns its C object and frees it exactly once when collected. Objects that
borrow from a parent keep the parent alive: a Population's genome views (``pop[i]``), a
NetworkState's Network, a ControllerState's Controller, a Controller's network, a Trial's biped
view, a TrialConfig's ``biped`` settings. A genome view refers to individual i of the
Population's current generation; after ``advance()`` it raises StateError (``clone()`` it to keep
it). Sensor, target, activation and pose vectors are numpy float64 arrays.

Threads: long calls (Population creation/advance/save/load, Biped creation/step, Trial creation/
tick/run, run_trial, NetworkState.run, Digraph.census/randomize, motif_analyze, motif_pool) release
the GIL, so Python threads evaluate in parallel.
An object used by a long call in one thread refuses conflicting calls from other threads with
StateError instead of racing (genome views of one Population may be evaluated on many threads at
once, and set_fitness may be called concurrently for distinct individuals)."""

import collections as _collections
import difflib as _difflib
import inspect as _inspect
import json as _json
import types as _types

import numpy as _np

from ._errors import (NeatBipedError, InvalidArgError, NoMemError, IOFailedError, ParseError, SchemaError,
                      VersionError, NotFoundError, StateError, UnstableError, BufferError_, InternalError)
from . import core as _core
from .core import (NeatConfig, NodeInfo, ConnInfo, PopStats, Morphology, BipedConfig, ControllerScales, TrialConfig,
                   TrialResult, Genome, Population, Network, NetworkState, Biped, Controller, ControllerState, Trial, Gait,
                   BodySpec, Digraph, MotifConfig, MotifClass, MotifResult, Replay, ChampionDocument, ChampionResult,
                   Checkpoint, RunState, NoveltyArchive,
                   status_str, version, build_id, harness_strength, termination_str, distance_of_str, dof_name, segment_name, sensor_name, live_objects,
                   raise_status, run_trial, controller_inputs, controller_inputs_for, controller_inputs_for_gated, controller_outputs_for, read_file, write_file_atomic,
                   motif_num_classes, motif_num_motifs, motif_class_of_code, motif_class_of_igraph, motif_containment,
                   motif_class, motif_class_dot, motif_class_svg)

# Every NB_* constant of the C headers (status codes, enums, sizes).
for _k in dir(_core):
    if _k.startswith("NB_"):
        globals()[_k] = getattr(_core, _k)
del _k

__version__ = version()

FEMALE = _core.NB_SEX_FEMALE
MALE = _core.NB_SEX_MALE
NUM_SENSORS = _core.NB_SENSOR_COUNT          #: length of a sensor vector (Biped.sensors), the waist's angles last
NUM_SENSORS_NO_ANGLES = _core.NB_SENSOR_COUNT_NO_ANGLES  #: the 16 values before them (steps accept these too: angles 0)
NUM_TARGETS = _core.NB_CTRL_COUNT            #: length of a target vector (Biped.set_targets)
NUM_ANKLE_TARGETS = _core.NB_BIPED_ANKLE_TARGETS   #: length of an ankle target vector (Biped.set_ankle_targets)
ANKLE_TARGET_NAMES = ("ankle_r_sagittal", "ankle_r_coronal", "ankle_l_sagittal", "ankle_l_coronal")
NUM_DOFS = _core.NB_DOF_COUNT                #: length of joint_angles / dof_targets
NUM_SEGMENTS = _core.NB_SEG_COUNT
DOF_NAMES = tuple(dof_name(i) for i in range(NUM_DOFS))
SEGMENT_NAMES = tuple(segment_name(i) for i in range(NUM_SEGMENTS))
SENSOR_NAMES = tuple(sensor_name(i) for i in range(NUM_SENSORS))
TARGET_NAMES = tuple(n[len("joint_"):] for n in SENSOR_NAMES[:NUM_TARGETS])


def controller_inputs_layout(num_inputs):
    """(clock, vestibular): whether a controller genome of num_inputs inputs has the clock (sin, cos of its
    phase: inputs 11 and 12) and the vestibular sense (the waist's roll, pitch, yaw: its last three inputs);
    11 neither, 13 the clock, 14 the vestibular sense, 16 both. InvalidArgError naming any other count.
    The inverse of controller_inputs_for(clock, vestibular)."""
    clock, vestibular = _core.controller_inputs_layout(num_inputs)
    return clock, vestibular


def controller_inputs_layout_gated(num_inputs):
    """(clock, vestibular, gated) for any controller genome's input count, gated inputs (trial.gated_inputs,
    session 17: 25 with the clock, 31 with the vestibular sense too) included. InvalidArgError naming a count that
    is no layout. The inverse of controller_inputs_for_gated(clock, vestibular, gated)."""
    clock, vestibular, gated = _core.controller_inputs_layout_gated(num_inputs)
    return clock, vestibular, gated


def _prop(cls, name, conv=None, doc=None):
    """Turns the argument-free method cls.name into a read-only property (conv applied to its value)."""
    f = getattr(cls, name)
    if isinstance(f, property):
        raise RuntimeError("%s.%s is already a property" % (cls.__name__, name))
    get = f if conv is None else (lambda self: conv(f(self)))
    setattr(cls, name, property(get, doc=doc or f.__doc__))


def _fields(obj):
    return [k for k, v in type(obj).__dict__.items() if isinstance(v, property) and k not in ("thisown",)]


def _struct_repr(self):
    return "%s(%s)" % (type(self).__name__, ", ".join("%s=%r" % (k, getattr(self, k)) for k in _fields(self)
                                                     if not isinstance(getattr(self, k), BipedConfig)))


for _cls in (NeatConfig, NodeInfo, ConnInfo, PopStats, BipedConfig, ControllerScales, TrialConfig, TrialResult,
             RunState):
    _cls.__repr__ = _struct_repr
    _cls.as_dict = lambda self: {k: getattr(self, k) for k in _fields(self)}
del _cls

# ------------------------------------------------------------------ NeatConfig


def _neat_from_json(cls, text, num_inputs=0, num_outputs=0):
    """Defaults updated with the fields of a JSON document (bare object or {"neat": {...}})."""
    c = cls(num_inputs, num_outputs)
    c.update_json(text)
    return c


def _neat_load(cls, path):
    """Defaults updated with the fields of a config file."""
    c = cls()
    c.update_file(path)
    return c


NeatConfig.from_json = classmethod(_neat_from_json)
NeatConfig.load = classmethod(_neat_load)
def _neat_config_from_text(text):
    """Module-level, so that pickle can name it (it cannot name a classmethod's function)."""
    return NeatConfig.from_json(text)


NeatConfig.__reduce__ = lambda self: (_neat_config_from_text, (self.to_json(),))

# ------------------------------------------------------------------ TrialConfig: keep-alive of .biped

_trial_biped = TrialConfig.biped


def _trial_biped_get(self):
    b = _trial_biped.fget(self)
    b._parent = self  # the BipedConfig points into this TrialConfig
    return b


TrialConfig.biped = property(_trial_biped_get, _trial_biped.fset, doc="physics settings (a view into this config)")


def _trial_from_json(cls, text):
    c = cls()
    c.update_json(text)
    return c


TrialConfig.from_json = classmethod(_trial_from_json)


def _trial_from_recorded(cls, text):
    """The trial settings a champion or checkpoint document recorded (its "trial" member): every field
    comes from the document, never from today's defaults (fields added after the file was written
    read as what it ran with), so a replay repeats the measured trial."""
    c = cls()
    c.update_recorded_json(text)
    return c


TrialConfig.from_recorded = classmethod(_trial_from_recorded)

_dof_prop = TrialConfig.distance_of


def _dof_set(self, v):
    if isinstance(v, str):
        self.set_distance_of_name(v)   # the C names (nb_distance_of_from_name)
    else:
        _dof_prop.fset(self, v)


TrialConfig.distance_of = property(_dof_prop.fget, _dof_set,
                                   doc="NB_DISTANCE_FOOT_AND_COM (or 'hindmost_foot_and_com': the hindmost foot's "
                                       "travel, capped by the CoM's) or NB_DISTANCE_HINDMOST_FOOT ('hindmost_foot')")
TrialConfig.as_dict = lambda self: _json.loads(self.to_json())
TrialConfig.as_dict.__doc__ = "The settings as the JSON \"trial\" member has them (names, not enum numbers)."

Champion = _collections.namedtuple("Champion", "genome morph trial provenance result")
Champion.__doc__ = """A champion file: genome (Genome), morph (the Morphology it was evolved for, or None), trial
(the TrialConfig it was measured with, or None), provenance and result (dicts, as recorded)."""


def _gait_metrics(self):
    """The gait metrics (include/neatbiped/gait.h) as a dict; pairs are [right, left], None where undefined."""
    return _json.loads(self.metrics_json())


Gait.metrics = _gait_metrics


def load_champion(path):
    """Reads a champion file written by evolve (a plain genome file gives morph and trial None), so
    that ``run_trial(c.genome, c.morph, c.trial)`` repeats the recorded trial. The C library reads
    the file (nb_champion_load: duplicate members refused, errors naming file, field and value)."""
    d = ChampionDocument.load(path)
    name = d.morph_name()
    prov = {}
    if d.has_provenance():
        prov = {"seed": str(d.provenance_seed()), "generation": d.provenance_generation(),
                "wall_time_s": d.provenance_wall_time_s(), "evaluations": d.provenance_evaluations()}
        for key, value in (("command", d.provenance_command()), ("morph", name),
                           ("library", d.provenance_library()), ("build", d.provenance_build())):
            if value is not None:
                prov[key] = value
    r = d.result()
    result = {} if r is None else {"distance_m": r.distance_m, "duration_s": r.duration_s,
                                   "termination": r.termination_name(), "harness": r.harness,
                                   "fitness_in_generation": r.fitness_in_generation}
    return Champion(d.genome(), Morphology.from_name(name) if name is not None else None, d.trial(), prov, result)


# ------------------------------------------------------------------ Genome


for _name, _doc in (("num_inputs", "sensor inputs (biases excluded)"), ("num_outputs", "output neurons"),
                   ("num_nodes", "all neurons, biases included"), ("num_conns", "connection genes"),
                   ("view_index", "index of the individual a view refers to (-1 for an owned genome)"),
                   ("view_generation", "generation a view refers to (-1 for an owned genome)")):
    _prop(Genome, _name, doc=_doc)
_prop(Genome, "is_view", bool, "True for a view of a Population's individual, False for an owned genome")
_prop(Genome, "is_valid", bool, "True if usable (owned, or a view of the Population's current generation)")


def _genome_repr(self):
    if not self.is_valid:
        return "<Genome: stale view of individual %d of generation %d>" % (self.view_index, self.view_generation)
    kind = "view" if self.is_view else "owned"
    return "<Genome %s: %d inputs, %d outputs, %d nodes, %d conns>" % (
        kind, self.num_inputs, self.num_outputs, self.num_nodes, self.num_conns)


def _genome_nodes(self):
    """All neuron genes (list of NodeInfo), genome node order."""
    return [self.node(i) for i in range(self.num_nodes)]


def _genome_conns(self):
    """All connection genes (list of ConnInfo), marker order."""
    return [self.conn(i) for i in range(self.num_conns)]


def _genome_motifs(self, config=None, **fields):
    """motif_analyze(self, config, **fields): motif census of this genome's network and its significance."""
    return motif_analyze(self, config, **fields)


def _genome_eq(self, other):
    if not isinstance(other, Genome):
        return NotImplemented
    return _json.loads(self.to_json()) == _json.loads(other.to_json())


Genome.__repr__ = _genome_repr
Genome.nodes = property(_genome_nodes, doc=_genome_nodes.__doc__)
Genome.conns = property(_genome_conns, doc=_genome_conns.__doc__)
Genome.digraph = lambda self: Digraph.from_genome(self)
Genome.digraph.__doc__ = "The genome's network as a Digraph (one node per neuron, one edge per connection gene)."
Genome.motifs = _genome_motifs
Genome.__eq__ = _genome_eq
Genome.__hash__ = None
Genome.to_dict = lambda self: _json.loads(self.to_json())
Genome.__reduce__ = lambda self: (Genome.from_json, (self.to_json(),))
Genome.__copy__ = lambda self: self.clone()
Genome.__deepcopy__ = lambda self, memo: self.clone()

# ------------------------------------------------------------------ Population


_prop(Population, "size", doc="individuals per generation (also len(pop))")
_prop(Population, "generation", doc="current generation number")
_prop(Population, "best_fitness", doc="fitness of the best genome ever seen (0 before the first advance)")


def _pop_getitem(self, i):
    n = self.size
    if not isinstance(i, int):
        raise TypeError("Population indices are integers, not %s" % type(i).__name__)
    if i < 0:
        i += n
    if not 0 <= i < n:
        raise IndexError("Population index %d outside [0, %d)" % (i, n))
    return self.genome(i)


def _pop_best(self):
    """(Genome, fitness) of the best genome ever seen, an owned copy; None before the first advance."""
    g = self.best_clone()
    return None if g is None else (g, self.best_fitness)


def _pop_evaluate(self, fitness, workers=1):
    """Calls fitness(genome) -> float for every individual and reports the results; with workers > 1
    a thread pool runs the calls (useful when fitness spends its time in GIL-free calls such as
    run_trial). Returns the list of fitnesses."""
    n = self.size
    if workers <= 1:
        out = []
        for i in range(n):
            f = float(fitness(self.genome(i)))
            self.set_fitness(i, f)
            out.append(f)
        return out
    from concurrent.futures import ThreadPoolExecutor

    def one(i):
        f = float(fitness(self.genome(i)))
        self.set_fitness(i, f)
        return f

    with ThreadPoolExecutor(max_workers=workers) as ex:
        return list(ex.map(one, range(n)))


def _pop_run_trials(self, morph, trial=None, harness=0.0, threads=1):
    """Runs every individual's trial on morph with trial (a TrialConfig; None = the defaults) at
    harness strength harness, on up to threads threads with the GIL released (nb_pop_run_trials in C:
    the same bits on any number of threads), and reports each fitness. Returns the fitnesses (a float64
    array, individual order). What evolve does for a generation before advance()."""
    return self.run_trials_into(morph, trial if trial is not None else TrialConfig(), float(harness), int(threads),
                                self.size)


Population.run_trials = _pop_run_trials
Population.__len__ = lambda self: self.size
Population.__getitem__ = _pop_getitem
Population.__iter__ = lambda self: (self.genome(i) for i in range(self.size))
Population.best = _pop_best
Population.evaluate = _pop_evaluate
Population.__repr__ = lambda self: "<Population: %d individuals, generation %d>" % (self.size, self.generation)

# ------------------------------------------------------------------ Network and its state


for _cls in (Network, NetworkState):
    _prop(_cls, "num_inputs", doc="sensor inputs of the network (biases excluded)")
    _prop(_cls, "num_outputs", doc="output neurons of the network")
    _prop(_cls, "num_neurons", doc="all neurons of the network, biases included")
_prop(Network, "num_conns", doc="connections of the network")
_prop(Network, "state_size", doc="bytes of one state of this network (nb_net_state_size; for embedded hosts)")


def _state_step(self, inputs):
    """One synchronous cycle with these inputs (num_inputs values); returns the outputs."""
    return self.step_into(inputs, self.num_outputs)


def _state_run(self, inputs, cycles):
    """`cycles` cycles holding the same inputs (GIL released); returns the outputs after the last."""
    return self.run_into(inputs, cycles, self.num_outputs)


NetworkState.step = _state_step
NetworkState.run = _state_run
NetworkState.outputs = property(lambda self: self.outputs_into(self.num_outputs), doc="outputs of the last step")
NetworkState.activations = property(lambda self: self.activations_into(self.num_neurons),
                                    doc="all activations, genome node order")
NetworkState.network = property(lambda self: self._parent, doc="the Network this state belongs to")
Network.new_state = lambda self: NetworkState(self)
Network.__repr__ = lambda self: "<Network: %d inputs, %d outputs, %d neurons, %d conns>" % (
    self.num_inputs, self.num_outputs, self.num_neurons, self.num_conns)

# ------------------------------------------------------------------ Morphology, Biped, Controller, Trial

Morphology.__repr__ = lambda self: "Morphology(name=%r, sex=%s, height_m=%g, mass_kg=%g, breadth_m=%g)" % (
    self.name, "MALE" if self.sex == MALE else "FEMALE", self.height_m, self.mass_kg, self.breadth_m)
Morphology.scales = lambda self: ControllerScales.for_morph(self)

_biped_contacts = Biped.contacts
_biped_pose = Biped.segment_pose
_biped_com = Biped.com


def _biped_segment_pose(self, segment):
    """(position[3], quaternion x, y, z, w [4]) of a segment's CoM, world frame."""
    pos, quat = _biped_pose(self, segment)
    return pos, quat


def _biped_com2(self):
    """(position[3], velocity[3]) of the body CoM, world frame."""
    pos, vel = _biped_com(self)
    return pos, vel


Biped.contacts = property(lambda self: tuple(_biped_contacts(self)),
                          doc="(right, left) foot contact of the last step, 1 if touching")
Biped.segment_pose = _biped_segment_pose
Biped.com = property(_biped_com2, doc=_biped_com2.__doc__)
_prop(Biped, "ground_mask", doc="segments touching the ground after the last step: bit s for segment s")
Biped.touching = property(lambda self: tuple(SEGMENT_NAMES[s] for s in range(NUM_SEGMENTS) if self.ground_mask >> s & 1),
                          doc="names of the segments touching the ground after the last step")
_prop(Biped, "sensors", doc="the 19 sensor values (SENSOR_NAMES order: the waist's roll, pitch, yaw last), a new float64 array")
_prop(Biped, "joint_angles", doc="the 15 joint angles (DOF_NAMES order), rad, mirrored per side")
_prop(Biped, "dof_targets", doc="the 15 servo targets in force (DOF_NAMES order), rad")
_prop(Biped, "time", doc="simulated seconds since creation")
_prop(Biped, "dt", doc="the physics step, s")
_prop(Biped, "joint_gap", doc="largest joint pivot gap of the last step, m")
_prop(Biped, "is_view", bool, "True for the read-only view of a Trial's biped")
Biped.sensors_dict = property(lambda self: dict(zip(SENSOR_NAMES, self.sensors.tolist())),
                              doc="the sensor values by name")
Biped.__repr__ = lambda self: "<Biped%s at t = %.4f s>" % (" (trial view)" if self.is_view else "", self.time)

_prop(Controller, "net", doc="the network both sides share (keeps the Controller alive)")
_prop(Controller, "state_size", doc="bytes of one ControllerState (nb_controller_state_size; for embedded hosts)")
_prop(Controller, "num_inputs", doc="network inputs of the genome: 11, 13 with the clock (sin, cos of its phase), 14 with "
                                    "the vestibular sense (the waist's roll, pitch, yaw), 16 with both (controller_inputs_layout)")
_prop(Controller, "num_outputs", doc="network outputs of the genome: 4, or 6 with the ankles (trial.ankle_outputs; "
                                     "ControllerState.ankle_targets)")
Controller.new_state = lambda self, scales: ControllerState(self, scales)
Trial.run = lambda self, max_ticks=-1: self.run_to_end(max_ticks)
Trial.run.__doc__ = "Ticks to the end (GIL released) and returns the TrialResult."
_prop(Trial, "result", doc="the TrialResult so far (final once tick() returned True), a copy")
_prop(Trial, "targets", doc="the last 7 targets sent to the biped (TARGET_NAMES order)")
_prop(Trial, "ankle_targets", doc="the last 4 ankle targets sent to the biped (ANKLE_TARGET_NAMES order; 0.5 each "
                                  "without trial.ankle_outputs)")
_prop(Trial, "message", doc="why the trial ended as unstable (\"\" for any other ending or while it runs)")
_prop(Trial, "biped", doc="read-only view of the trial's biped (keeps the Trial alive)")
TrialResult.termination_str = property(lambda self: self.termination_name(),
                                       doc='"running", "time", "fell", "unstable" or "touched"')
TrialResult.path = property(lambda self: [(self.path_x(i), self.path_y(i)) for i in range(self.path_samples)],
                            doc="the centre of mass's path: (x forward, y left) offsets from its start in metres, "
                                "one point a second while the trial ran (novelty search's behaviour)")

# ------------------------------------------------------------------ BodySpec


def _flat_prop(flat, shape, doc):
    def get(self):
        a = getattr(self, flat)().reshape(shape)
        a.flags.writeable = False
        return a
    return property(get, doc=doc)


BodySpec.seg_size = _flat_prop("seg_size_flat", (NUM_SEGMENTS, 3),
                               "box extents x (depth), y (width), z (length) of every segment [8, 3], m")
BodySpec.seg_mass = _flat_prop("seg_mass_flat", (NUM_SEGMENTS,), "segment masses [8], kg")
BodySpec.seg_inertia = _flat_prop("seg_inertia_flat", (NUM_SEGMENTS, 3),
                                  "principal moments about each segment's CoM [8, 3], kg m^2")
BodySpec.dof_range = _flat_prop("dof_range_flat", (NUM_DOFS, 2), "joint ranges [15, 2] (min, max), rad")
BodySpec.dof_torque = _flat_prop("dof_torque_flat", (NUM_DOFS,), "joint torque limits [15], N m")
_BODY_FIELDS = ("seg_size", "seg_mass", "seg_inertia", "dof_range", "dof_torque", "total_mass", "leg_length",
                "hip_offset", "ankle_offset", "stature")
BodySpec.as_dict = lambda self: {k: getattr(self, k) for k in _BODY_FIELDS}
BodySpec.as_dict.__doc__ = "every field by name (arrays as numpy arrays)"
BodySpec.__repr__ = lambda self: "<BodySpec: %.3f kg, stature %.3f m, leg %.3f m>" % (
    self.total_mass, self.stature, self.leg_length)

# ------------------------------------------------------------------ motif analysis


def _edge_array(edges, what, num_nodes):
    """edges (pairs, an (E, 2) array, or a flat even-length sequence) -> flat C-int array."""
    e = _np.asarray(edges)
    if e.size == 0:
        return _np.zeros(0, dtype=_np.intc)
    if e.ndim == 2 and e.shape[1] == 2:
        e = e.reshape(-1)
    if e.ndim != 1 or e.shape[0] % 2:
        raise InvalidArgError("%s: edges must be (from, to) pairs, got an array of shape %s" % (what, _np.shape(edges)))
    if e.dtype == _np.bool_ or not _np.issubdtype(e.dtype, _np.integer):
        raise InvalidArgError("%s: node indices must be integers, got %s" % (what, e.dtype))
    info = _np.iinfo(_np.intc)
    bad = _np.nonzero((e < info.min) | (e > info.max))[0]
    if bad.size:
        k = int(bad[0]) // 2
        raise InvalidArgError("%s: edge %d (%d -> %d) has a node out of range 0..%d" % (
            what, k, int(e[2 * k]), int(e[2 * k + 1]), num_nodes - 1))
    return _np.ascontiguousarray(e, dtype=_np.intc)


_digraph_init = Digraph.__init__


def _digraph_new(self, num_nodes, edges=()):
    """Graph on num_nodes nodes 0 .. num_nodes-1 with edges given as (from, to) pairs (a list of pairs
    or an (E, 2) integer array). Self-loops and repeated edges are dropped."""
    _digraph_init(self, num_nodes, _edge_array(edges, "Digraph", num_nodes))


_digraph_add_edges = Digraph.add_edges


def _digraph_add_edges2(self, edges):
    """Adds (from, to) pairs, all or none: on any error the graph is unchanged."""
    _digraph_add_edges(self, _edge_array(edges, "Digraph.add_edges", self.num_nodes))


def _digraph_edges(self):
    """The edges in insertion order, an (E, 2) C-int array of (from, to)."""
    return self.edges_into(2 * self.num_edges).reshape(-1, 2)


def _digraph_census(self, size=0, induced=False):
    """Counts of every connected motif class: size 3 (13 counters, index = class id), 4 (199) or
    0 (212: the 3-node classes then the 4-node classes; see motif_classes). induced=True counts
    induced subgraphs (mfinder, FANMOD, igraph), False every subgraph (MAVisto F1, the paper's).
    Returns a uint64 array; the GIL is released."""
    n = motif_num_motifs(size)
    if n == 0:
        raise InvalidArgError("Digraph.census: size = %r (expected 3, 4 or 0 for both)" % (size,))
    return self.census_into(size, 1 if induced else 0, n)


_digraph_randomize = Digraph.randomize


def _digraph_randomize2(self, config=None, index=0):
    """(random network number index of motif_analyze(self, config), accepted switches): the
    degree-preserving randomisation of config's null model (None: MotifConfig()). GIL released."""
    return tuple(_digraph_randomize(self, config, index))


def _digraph_eq(self, other):
    if not isinstance(other, Digraph):
        return NotImplemented
    return self.num_nodes == other.num_nodes and \
        set(map(tuple, self.edges.tolist())) == set(map(tuple, other.edges.tolist()))


Digraph.__init__ = _digraph_new
Digraph.add_edges = _digraph_add_edges2
Digraph.census = _digraph_census
Digraph.randomize = _digraph_randomize2
_digraph_has_edge = Digraph.has_edge
Digraph.has_edge = lambda self, u, v: bool(_digraph_has_edge(self, u, v))
Digraph.has_edge.__doc__ = "True if u -> v is an edge (False for nodes out of range)."
Digraph.__contains__ = lambda self, edge: Digraph.has_edge(self, *edge)
_prop(Digraph, "num_nodes", doc="number of nodes")
_prop(Digraph, "num_edges", doc="number of directed edges (a mutual pair counts 2)")
_prop(Digraph, "num_mutual", doc="number of mutual pairs {u, v} (u -> v and v -> u)")
Digraph.edges = property(_digraph_edges, doc=_digraph_edges.__doc__)
Digraph.__eq__ = _digraph_eq
Digraph.__hash__ = None
Digraph.__copy__ = lambda self: self.clone()
Digraph.__deepcopy__ = lambda self, memo: self.clone()
Digraph.__reduce__ = lambda self: (Digraph, (self.num_nodes, self.edges.tolist()))
Digraph.__repr__ = lambda self: "<Digraph: %d nodes, %d edges, %d mutual pairs>" % (
    self.num_nodes, self.num_edges, self.num_mutual)

_NULL_MODELS = {"mutual": _core.NB_MOTIF_NULL_MUTUAL, "degree": _core.NB_MOTIF_NULL_DEGREE}
_motif_config_init = MotifConfig.__init__
_MOTIF_FIELDS = ("size", "induced", "num_random", "seed", "switches_per_edge", "null_model", "num_threads")


def _motif_config_new(self, **fields):
    """The defaults (both sizes, non-induced = MAVisto F1, 1000 random networks, seed 1, 100 switches
    per edge, null_model "mutual" (mfinder's), all cores), then the given fields, e.g.
    MotifConfig(size=3, num_random=200, null_model="degree", induced=True)."""
    _motif_config_init(self)
    self.update(**fields)


def _motif_config_update(self, **fields):
    """Sets the given fields (unknown names raise TypeError; nothing is set then)."""
    unknown = [k for k in fields if k not in _MOTIF_FIELDS]
    if unknown:
        raise TypeError("MotifConfig has no field %s (fields: %s)" % (", ".join(map(repr, unknown)),
                                                                      ", ".join(_MOTIF_FIELDS)))
    for k, v in fields.items():
        setattr(self, k, v)
    return self


_null_prop = MotifConfig.null_model


def _null_set(self, v):
    if isinstance(v, str):
        if v not in _NULL_MODELS:
            raise InvalidArgError("MotifConfig.null_model: %r (expected 'mutual' or 'degree')" % v)
        v = _NULL_MODELS[v]
    _null_prop.fset(self, v)


MotifConfig.__init__ = _motif_config_new
MotifConfig.update = _motif_config_update
MotifConfig.null_model = property(_null_prop.fget, _null_set,
                                  doc="NB_MOTIF_NULL_MUTUAL (or 'mutual': in/out degrees and mutual edges kept, "
                                      "mfinder) or NB_MOTIF_NULL_DEGREE ('degree': in/out degrees only, igraph)")
_ind_prop = MotifConfig.induced
MotifConfig.induced = property(lambda self: bool(_ind_prop.fget(self)), lambda self, v: _ind_prop.fset(self, int(v)),
                               doc="True: induced counts (mfinder/igraph); False: non-induced (MAVisto F1, the paper's)")
MotifConfig.as_dict = lambda self: {k: getattr(self, k) for k in _MOTIF_FIELDS}
MotifConfig.__repr__ = lambda self: "MotifConfig(%s)" % ", ".join("%s=%r" % kv for kv in self.as_dict().items())
MotifConfig.__eq__ = lambda self, o: isinstance(o, MotifConfig) and self.as_dict() == o.as_dict()
MotifConfig.__hash__ = None
MotifConfig.__reduce__ = lambda self: (_motif_config_from_dict, (self.as_dict(),))


def _motif_config_from_dict(d):
    return MotifConfig(**d)


MotifClass.class_id = property(lambda self: self.id, doc="class id (same as id)")
MotifClass.__repr__ = lambda self: ("MotifClass(size=%d, class_id=%d, code=%d, igraph_isoclass=%d, num_edges=%d, "
                                    "num_mutual=%d)" % (self.size, self.id, self.code, self.igraph_isoclass,
                                                        self.num_edges, self.num_mutual))


def motif_classes(size=0):
    """The connected classes in census order: 13 of size 3, 199 of size 4, or (size 0) both."""
    sizes = (3, 4) if size == 0 else (size,)
    if motif_num_motifs(size) == 0:
        raise InvalidArgError("motif_classes: size = %r (expected 3, 4 or 0 for both)" % (size,))
    return [motif_class(k, i) for k in sizes for i in range(motif_num_classes(k))]


class MotifStat(_collections.namedtuple("MotifStat", "size class_id code igraph_isoclass real mean sd z p")):
    """Statistics of one motif class in a MotifResult: size (3 or 4), class_id (see motif.h), code
    (canonical adjacency code = mfinder id), igraph_isoclass, real (count in the network), mean and
    sd over the random networks, z = (real - mean) / sd, p = fraction of random networks with a
    count >= real (the paper's p)."""
    __slots__ = ()

    def motif_class(self):
        """The MotifClass of this motif."""
        return motif_class(self.size, self.class_id)

    def svg(self, caption=None):
        """SVG picture of the class (caption e.g. "p = %.3g" % stat.p)."""
        return motif_class_svg(self.size, self.class_id, caption)

    def dot(self, caption=None):
        """Graphviz DOT text of the class."""
        return motif_class_dot(self.size, self.class_id, caption)


def _mr_layout(self):
    lay = self.__dict__.get("_layout")
    if lay is None:
        n = self.num_motifs
        st = [self.get(i) for i in range(n)]
        sizes = _np.array([s.size for s in st], dtype=_np.intc)
        ids = _np.array([s.id for s in st], dtype=_np.intc)
        classes = [motif_class(int(k), int(i)) for k, i in zip(sizes, ids)]
        lay = (sizes, ids, _np.array([c.code for c in classes], dtype=_np.uint32),
               _np.array([c.igraph_isoclass for c in classes], dtype=_np.intc))
        for a in lay:
            a.flags.writeable = False
        self.__dict__["_layout"] = lay
    return lay


def _mr_stats(self):
    a = self.__dict__.get("_stats")
    if a is None:
        a = self.stats_into(5 * self.num_motifs).reshape(-1, 5)
        a.flags.writeable = False
        self.__dict__["_stats"] = a
    return a


def _mr_item(self, i):
    n = self.num_motifs
    if not isinstance(i, (int, _np.integer)):
        raise TypeError("MotifResult indices are integers, not %s" % type(i).__name__)
    i = int(i)
    if i < 0:
        i += n
    if not 0 <= i < n:
        raise IndexError("MotifResult index %d outside [0, %d)" % (i, n))
    sizes, ids, codes, iso = _mr_layout(self)
    real, mean, sd, z, p = _mr_stats(self)[i].tolist()
    return MotifStat(int(sizes[i]), int(ids[i]), int(codes[i]), int(iso[i]), real, mean, sd, z, p)


def _mr_significant(self, alpha=0.05):
    """The motifs with p < alpha (list of MotifStat, census order)."""
    return [s for s in self if s.p < alpha]


def _mr_as_arrays(self):
    """Every column as a numpy array (size, class_id, code, igraph_isoclass, real, mean, sd, z, p),
    e.g. for pandas.DataFrame(result.as_arrays())."""
    sizes, ids, codes, iso = _mr_layout(self)
    st = _mr_stats(self)
    d = {"size": sizes, "class_id": ids, "code": codes, "igraph_isoclass": iso}
    for k, name in enumerate(("real", "mean", "sd", "z", "p")):
        d[name] = st[:, k]
    return d


def _mr_col(k, doc):
    return property(lambda self: _mr_stats(self)[:, k], doc=doc)


def _mr_random_counts(self):
    """Counts of every random network, a uint64 array [num_random, num_motifs]."""
    return self.random_counts_into(self.num_random * self.num_motifs).reshape(self.num_random, self.num_motifs)


_prop(MotifResult, "num_motifs", doc="number of motifs (13, 199 or 212)")
_prop(MotifResult, "num_random", doc="number of random networks")
_prop(MotifResult, "config", doc="copy of the MotifConfig the result was made with (for a pool: the first's)")
MotifResult.real_counts = property(lambda self: self.real_counts_into(self.num_motifs),
                                   doc="counts in the real network, a uint64 array [num_motifs]")
MotifResult.random_counts = property(_mr_random_counts, doc=_mr_random_counts.__doc__)
MotifResult.sizes = property(lambda self: _mr_layout(self)[0], doc="motif sizes [num_motifs] (3 or 4)")
MotifResult.class_ids = property(lambda self: _mr_layout(self)[1], doc="class ids [num_motifs]")
MotifResult.codes = property(lambda self: _mr_layout(self)[2], doc="canonical codes (mfinder ids) [num_motifs]")
MotifResult.igraph_isoclasses = property(lambda self: _mr_layout(self)[3], doc="igraph isoclass numbers [num_motifs]")
MotifResult.real = _mr_col(0, "frequency in the real network [num_motifs]")
MotifResult.mean = _mr_col(1, "mean frequency over the random networks [num_motifs]")
MotifResult.sd = _mr_col(2, "sample standard deviation over the random networks [num_motifs]")
MotifResult.z = _mr_col(3, "(real - mean) / sd [num_motifs] (0 if sd = 0 and real = mean, else +-inf when sd = 0)")
MotifResult.p = _mr_col(4, "fraction of random networks with a frequency >= real [num_motifs]")
MotifResult.__len__ = lambda self: self.num_motifs
MotifResult.__getitem__ = _mr_item
MotifResult.__iter__ = lambda self: (_mr_item(self, i) for i in range(self.num_motifs))
MotifResult.significant = _mr_significant
MotifResult.as_arrays = _mr_as_arrays
MotifResult.__repr__ = lambda self: "<MotifResult: %d motifs, %d random networks, %d with p < 0.05>" % (
    self.num_motifs, self.num_random, len(self.significant()))

_motif_analyze = _core.motif_analyze
_motif_pool = _core.motif_pool


def motif_analyze(graph, config=None, **fields):
    """Motif census of graph (a Digraph or a Genome) and of config.num_random degree-preserving random
    networks, with each motif's z-score and p-value; returns a MotifResult. config None =
    MotifConfig(); keyword fields override it (motif_analyze(g, size=3, num_random=200)). The same
    graph and config give the same result whatever num_threads. The GIL is released."""
    if isinstance(graph, Genome):
        graph = Digraph.from_genome(graph)
    if fields:
        config = (config.copy() if config is not None else MotifConfig()).update(**fields)
    return _motif_analyze(graph, config)


def motif_pool(results):
    """Pools MotifResults made with the same size, induced and num_random (e.g. several champions):
    the real counts are summed, and random network r of the pool is the sum of random network r of
    every result; mean, sd, z and p are those of the sums. The GIL is released."""
    return _motif_pool(tuple(results))

# ------------------------------------------------------------------ replay viewer

_prop(Replay, "num_frames", doc="frames recorded (run(): the start and one per control tick, ticks + 1)")
_prop(Replay, "result", doc="the trial's TrialResult as of the last frame, a copy")
Replay.__repr__ = lambda self: "<Replay: %d frames>" % self.num_frames


def replays_to_html(replays):
    """The viewer page (text) of several Replays side by side, on one clock."""
    return _core.replays_to_html(tuple(replays))


def write_replays_html(replays, path):
    """Writes the viewer page of several Replays side by side to path atomically (on any error the old
    file is left as it was and no partial page exists)."""
    _core.write_replays_html(tuple(replays), path)


def _as_list(x):
    return list(x) if isinstance(x, (list, tuple)) else [x]


def replay_html(genomes, out_path, morph=None, seconds=None, harness=0.0, trial=None, labels=None):
    """Runs each genome's trial, records it, and writes the viewer page (one self-contained HTML file,
    several replays side by side) to out_path atomically, as ``replay GENOME --html FILE`` does;
    returns the Replays.

    genomes: a genome or champion file's path, a Genome, a Champion, or a list of them. morph: a name
    or Morphology, or a list of them (one genome and several bodies: the genome on each body); None =
    what the champion file records, else female-p50. trial: a TrialConfig (None = the settings the
    champion file records, else the defaults). seconds: the trial's length (overrides them, as
    replay --seconds). harness: the harness strength (replay --harness). labels: the names shown on
    the page (default: the file paths as given). A file that cannot be read or parsed raises naming
    it, and no page is written."""
    items = _as_list(genomes)
    morphs = _as_list(morph) if morph is not None else [None]
    if len(items) == 1 and len(morphs) > 1:
        items = items * len(morphs)
    elif len(morphs) == 1:
        morphs = morphs * len(items)
    elif len(morphs) != len(items):
        raise InvalidArgError("replay_html: %d genomes and %d morphologies (give one, or one per genome)"
                              % (len(items), len(morphs)))
    if labels is not None and len(_as_list(labels)) != len(items):
        raise InvalidArgError("replay_html: %d labels for %d replays" % (len(_as_list(labels)), len(items)))
    if seconds is not None and not (isinstance(seconds, (int, float)) and 1e-3 <= seconds <= 3600):
        raise InvalidArgError("replay_html: seconds = %r (expected a number in [0.001, 3600])" % (seconds,))
    replays = []
    for k, (item, m) in enumerate(zip(items, morphs)):
        label = None
        if isinstance(item, str):
            try:
                label, c = item, load_champion(item)
            except NeatBipedError as e:   # every message names the file
                if item in str(e):
                    raise
                raise type(e)("%s: %s" % (item, e)) from None
        elif isinstance(item, Champion):
            label, c = "champion", item
        elif isinstance(item, Genome):
            label, c = "genome", Champion(item, None, None, {}, {})
        else:
            raise TypeError("replay_html: genome %d is a %s (expected a path, a Genome or a Champion)"
                            % (k, type(item).__name__))
        if labels is not None:
            label = str(_as_list(labels)[k])
        if m is None:
            m = c.morph if c.morph is not None else Morphology.from_name("female-p50")
        elif isinstance(m, str):
            m = Morphology.from_name(m)
        cfg = (trial if trial is not None else c.trial if c.trial is not None else TrialConfig()).copy()
        if seconds is not None:
            cfg.duration_s = float(seconds)
            cfg.unassisted_duration_s = 0.0   # the one length, with or without harness (as replay)
        replays.append(Replay.run(c.genome, m, cfg, float(harness), label))
    write_replays_html(replays, out_path)
    return replays


# ------------------------------------------------------------------ value classes: no new attributes

ConnInfo.from_ = property(lambda self: self._from, doc='source neuron marker (the JSON\'s "from")')


def _closed(cls):
    """Setting an attribute that is not a field raises AttributeError (naming the nearest field), so
    that a misspelt field (``cfg.duraton_s = 5``) cannot pass silently."""
    def __setattr__(self, name, value):
        if name == "thisown":
            self.this.own(value)
        elif name in ("this", "_parent") or isinstance(getattr(type(self), name, None), property):
            object.__setattr__(self, name, value)
        else:
            fields = [k for k in dir(type(self)) if isinstance(getattr(type(self), k, None), property)
                      and not k.startswith("_") and k != "thisown"]
            near = _difflib.get_close_matches(name, fields, 1)
            raise AttributeError("%s has no field %r%s" % (type(self).__name__, name,
                                                           " (did you mean %r?)" % near[0] if near else ""))
    cls.__setattr__ = __setattr__


for _cls in (NeatConfig, NodeInfo, ConnInfo, PopStats, Morphology, BipedConfig, ControllerScales, TrialConfig,
             TrialResult, MotifConfig):
    _closed(_cls)
del _cls

# copy.copy / copy.deepcopy give independent objects (a plain copy of the wrapper shared the C
# struct: changing the copy changed the original); pickling for the configs and bodies.
for _cls in (NeatConfig, NodeInfo, ConnInfo, PopStats, Morphology, BodySpec, BipedConfig, ControllerScales,
             TrialConfig, TrialResult, MotifConfig, MotifClass, _core.MotifStatC, RunState):
    _cls.__copy__ = lambda self: self.copy()
    _cls.__deepcopy__ = lambda self, memo: self.copy()
del _cls


def _biped_config_from_fields(fields):
    c = BipedConfig()
    for k, v in fields.items():
        setattr(c, k, v)
    return c


def _morph_from_fields(name, sex, height_m, mass_kg, breadth_m):
    try:
        m = Morphology.from_name(name)
        if (m.sex, m.height_m, m.mass_kg, m.breadth_m) == (sex, height_m, mass_kg, breadth_m):
            return m
    except NeatBipedError:
        pass
    return Morphology.from_measures(sex, height_m, mass_kg, breadth_m)


def _trial_config_from_text(text):
    return TrialConfig.from_json(text)


TrialConfig.__reduce__ = lambda self: (_trial_config_from_text, ('{"trial": %s}' % self.to_json(),))
BipedConfig.__reduce__ = lambda self: (_biped_config_from_fields, (
    {k: getattr(self, k) for k in _fields(self) if k != "thisown"},))
Morphology.__reduce__ = lambda self: (_morph_from_fields, (self.name, self.sex, self.height_m, self.mass_kg,
                                                             self.breadth_m))

# ------------------------------------------------------------------ NoveltyArchive (novelty.h)

_prop(NoveltyArchive, "dims", doc="values per behaviour")
_prop(NoveltyArchive, "capacity", doc="most behaviours kept (the oldest dropped first)")
_prop(NoveltyArchive, "size", doc="behaviours held now (also len(archive))")


def _novelty_entry(self, i):
    """Behaviour i of the archive (0 the oldest .. size - 1): its dims values, a new float64 array;
    InvalidArgError naming an index out of range."""
    return self.entry_into(i, self.dims)


def _novelty_score(self, behaviours, k):
    """The novelty of each of n behaviours (behaviours: a flat vector of n x dims values, row after
    row; a length not a multiple of dims raises, naming both): the mean Euclidean distance to its k
    nearest among the other n - 1 and the archive's (nb_novelty_score; GIL released). A float64 array
    of n values; the archive is not changed."""
    return self.score_into(behaviours, k, len(behaviours) // self.dims)


NoveltyArchive.entry = _novelty_entry
NoveltyArchive.score = _novelty_score
NoveltyArchive.__len__ = lambda self: self.size
NoveltyArchive.__repr__ = lambda self: "<NoveltyArchive: %d of %d behaviours of %d values>" % (
    self.size, self.capacity, self.dims)


def novelty_blend(fitness, novelty, weight, base):
    """base + (1 - weight) f' + weight n' for each individual, f' and n' the fitness and novelty scaled to
    [0, 1] over them ((x - min) / (max - min); 0 for all when all are equal) (nb_novelty_blend): a float64
    array. fitness and novelty: one finite value each per individual (lengths that differ raise, naming
    both); weight in [0, 1] (1: novelty alone); base >= 0."""
    return _core.novelty_blend_into(fitness, novelty, weight, base, len(fitness))


# ------------------------------------------------------------------ signatures of the wrapped functions

try:
    from ._signatures import SIGNATURES as _SIGNATURES   # written by setup.py from SWIG's autodoc
except ImportError:
    _SIGNATURES = {}


class _CDefault:
    """A default value as the C declaration gives it (shown by help(); never called with)."""
    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return self.text


def _c_params(sig):
    inner = sig[sig.index("(") + 1:sig.rindex(")")]
    parts, depth, cur = [], 0, ""
    for ch in inner:
        depth += ch in "(<[" and 1 or (ch in ")>]" and -1 or 0)
        if ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    parts.append(cur)
    params = []
    for p in (x.strip() for x in parts):
        if not p:
            continue
        decl, _, default = p.partition("=")
        name = decl.split()[-1].lstrip("*&")
        name = {"IN_ARRAY1": "values", "IN_IARRAY1": "values"}.get(name, name)   # numpy typemap names
        extra = {"default": _CDefault(default.strip())} if default else {}
        params.append(_inspect.Parameter(name, _inspect.Parameter.POSITIONAL_OR_KEYWORD, **extra))
    return params


def _apply_signatures():
    """Each SWIG proxy (which takes *args, **kwargs) gets its C parameter names: the signature line
    first in its docstring, and __signature__ for help() and inspect."""
    for key, sig in _SIGNATURES.items():
        sig = sig.replace("IN_IARRAY1", "values").replace("IN_ARRAY1", "values")
        owner, _, name = key.rpartition(".")
        f = vars(getattr(_core, owner)).get(name) if owner and hasattr(_core, owner) else vars(_core).get(name)
        if not isinstance(f, _types.FunctionType) or f.__module__ != _core.__name__:
            continue                                   # replaced in this package: it has its own
        doc = f.__doc__ or ""
        if not doc.lstrip().startswith(name + "("):
            f.__doc__ = sig + "\n\n" + doc.strip()
        try:
            f.__signature__ = _inspect.Signature(_c_params(sig))
        except (ValueError, IndexError):
            pass


_apply_signatures()

__all__ = [
    "NeatBipedError", "InvalidArgError", "NoMemError", "IOFailedError", "ParseError", "SchemaError", "VersionError",
    "NotFoundError", "StateError", "UnstableError", "BufferError_", "InternalError",
    "NeatConfig", "NodeInfo", "ConnInfo", "PopStats", "Morphology", "BipedConfig", "ControllerScales", "TrialConfig",
    "TrialResult", "Genome", "Population", "Network", "NetworkState", "Biped", "Controller", "ControllerState",
    "Trial", "BodySpec", "Digraph", "MotifConfig", "MotifClass", "MotifResult", "MotifStat", "motif_analyze",
    "motif_pool", "motif_class", "motif_classes", "motif_class_dot", "motif_class_svg", "motif_num_classes",
    "motif_num_motifs", "motif_class_of_code", "motif_class_of_igraph", "motif_containment",
    "Replay", "replay_html", "replays_to_html", "write_replays_html", "ChampionDocument", "ChampionResult",
    "Checkpoint", "RunState", "NoveltyArchive", "novelty_blend",
    "status_str", "version", "build_id", "harness_strength", "termination_str", "distance_of_str", "dof_name", "segment_name",
    "sensor_name", "live_objects", "raise_status", "read_file", "Champion", "load_champion", "write_file_atomic", "run_trial", "controller_inputs",
    "controller_inputs_for", "controller_inputs_for_gated", "controller_inputs_layout", "controller_inputs_layout_gated", "controller_outputs_for", "NUM_ANKLE_TARGETS", "ANKLE_TARGET_NAMES", "FEMALE", "MALE", "NUM_SENSORS", "NUM_SENSORS_NO_ANGLES", "NUM_TARGETS", "NUM_DOFS",
    "NUM_SEGMENTS", "DOF_NAMES", "SEGMENT_NAMES", "SENSOR_NAMES", "TARGET_NAMES",
]
