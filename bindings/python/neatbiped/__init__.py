"""neatbiped — Python bindings of libneatbiped (NEAT recurrent controllers for 3D bipedal walking,
after Allen & Faloutsos, "Complex Networks of Simple Neurons for Bipedal Locomotion").

Classes: Genome, NeatConfig, Population, Network, NetworkState, Morphology, BipedConfig, Biped,
Controller, ControllerScales, ControllerState, TrialConfig, Trial, TrialResult; functions
run_trial, controller_inputs, harness_strength. Every C error status raises a subclass of
NeatBipedError (see neatbiped._errors) whose text is the library's message.

Ownership: every object owns its C object and frees it exactly once when collected. Objects that
borrow from a parent keep the parent alive: a Population's genome views (``pop[i]``), a
NetworkState's Network, a ControllerState's Controller, a Controller's network, a Trial's biped
view, a TrialConfig's ``biped`` settings. A genome view refers to individual i of the
Population's current generation; after ``advance()`` it raises StateError (``clone()`` it to keep
it). Sensor, target, activation and pose vectors are numpy float64 arrays.

Threads: long calls (Population creation/advance/save/load, Biped creation/step, Trial creation/
tick/run, run_trial, NetworkState.run) release the GIL, so Python threads evaluate in parallel.
An object used by a long call in one thread refuses conflicting calls from other threads with
StateError instead of racing (genome views of one Population may be evaluated on many threads at
once, and set_fitness may be called concurrently for distinct individuals)."""

import json as _json

import numpy as _np

from ._errors import (NeatBipedError, InvalidArgError, NoMemError, IOFailedError, ParseError, SchemaError,
                      VersionError, NotFoundError, StateError, UnstableError, BufferError_, InternalError)
from . import core as _core
from .core import (NeatConfig, NodeInfo, ConnInfo, PopStats, Morphology, BipedConfig, ControllerScales, TrialConfig,
                   TrialResult, Genome, Population, Network, NetworkState, Biped, Controller, ControllerState, Trial,
                   status_str, version, harness_strength, termination_str, dof_name, segment_name, sensor_name, live_objects,
                   raise_status,
                   run_trial, controller_inputs)

# Every NB_* constant of the C headers (status codes, enums, sizes).
for _k in dir(_core):
    if _k.startswith("NB_"):
        globals()[_k] = getattr(_core, _k)
del _k

__version__ = version()

FEMALE = _core.NB_SEX_FEMALE
MALE = _core.NB_SEX_MALE
NUM_SENSORS = _core.NB_SENSOR_COUNT          #: length of a sensor vector (Biped.sensors)
NUM_TARGETS = _core.NB_CTRL_COUNT            #: length of a target vector (Biped.set_targets)
NUM_DOFS = _core.NB_DOF_COUNT                #: length of joint_angles / dof_targets
NUM_SEGMENTS = _core.NB_SEG_COUNT
DOF_NAMES = tuple(dof_name(i) for i in range(NUM_DOFS))
SEGMENT_NAMES = tuple(segment_name(i) for i in range(NUM_SEGMENTS))
SENSOR_NAMES = tuple(sensor_name(i) for i in range(NUM_SENSORS))
TARGET_NAMES = tuple(n[len("joint_"):] for n in SENSOR_NAMES[:NUM_TARGETS])


def _fields(obj):
    return [k for k, v in type(obj).__dict__.items() if isinstance(v, property) and k not in ("thisown",)]


def _struct_repr(self):
    return "%s(%s)" % (type(self).__name__, ", ".join("%s=%r" % (k, getattr(self, k)) for k in _fields(self)
                                                     if not isinstance(getattr(self, k), BipedConfig)))


for _cls in (NeatConfig, NodeInfo, ConnInfo, PopStats, BipedConfig, ControllerScales, TrialConfig, TrialResult):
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
NeatConfig.__reduce__ = lambda self: (NeatConfig.from_json, (self.to_json(),))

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

# ------------------------------------------------------------------ Genome


def _genome_repr(self):
    if not self.is_valid():
        return "<Genome: stale view of individual %d of generation %d>" % (self._index_info())
    kind = "view" if self.is_view() else "owned"
    return "<Genome %s: %d inputs, %d outputs, %d nodes, %d conns>" % (
        kind, self.num_inputs(), self.num_outputs(), self.num_nodes(), self.num_conns())


def _genome_nodes(self):
    """All neuron genes (NodeInfo list)."""
    return [self.node(i) for i in range(self.num_nodes())]


def _genome_conns(self):
    """All connection genes (ConnInfo list), marker order."""
    return [self.conn(i) for i in range(self.num_conns())]


def _genome_eq(self, other):
    if not isinstance(other, Genome):
        return NotImplemented
    return _json.loads(self.to_json()) == _json.loads(other.to_json())


Genome.__repr__ = _genome_repr
Genome._index_info = lambda self: (self.view_index(), self.view_generation())
Genome.nodes = _genome_nodes
Genome.conns = _genome_conns
Genome.__eq__ = _genome_eq
Genome.__hash__ = None
Genome.to_dict = lambda self: _json.loads(self.to_json())
Genome.__reduce__ = lambda self: (Genome.from_json, (self.to_json(),))
Genome.__copy__ = lambda self: self.clone()
Genome.__deepcopy__ = lambda self, memo: self.clone()

# ------------------------------------------------------------------ Population


def _pop_getitem(self, i):
    n = self.size()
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
    return None if g is None else (g, self.best_fitness())


def _pop_evaluate(self, fitness, workers=1):
    """Calls fitness(genome) -> float for every individual and reports the results; with workers > 1
    a thread pool runs the calls (useful when fitness spends its time in GIL-free calls such as
    run_trial). Returns the list of fitnesses."""
    n = self.size()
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


Population.__len__ = lambda self: self.size()
Population.__getitem__ = _pop_getitem
Population.__iter__ = lambda self: (self.genome(i) for i in range(self.size()))
Population.best = _pop_best
Population.evaluate = _pop_evaluate
Population.__repr__ = lambda self: "<Population: %d individuals, generation %d>" % (self.size(), self.generation())

# ------------------------------------------------------------------ Network and its state


def _state_step(self, inputs):
    """One synchronous cycle with these inputs (num_inputs values); returns the outputs."""
    return self.step_into(inputs, self.num_outputs())


def _state_run(self, inputs, cycles):
    """`cycles` cycles holding the same inputs (GIL released); returns the outputs after the last."""
    return self.run_into(inputs, cycles, self.num_outputs())


NetworkState.step = _state_step
NetworkState.run = _state_run
NetworkState.outputs = property(lambda self: self.outputs_into(self.num_outputs()), doc="outputs of the last step")
NetworkState.activations = property(lambda self: self.activations_into(self.num_neurons()),
                                    doc="all activations, genome node order")
NetworkState.network = property(lambda self: self._parent, doc="the Network this state belongs to")
Network.new_state = lambda self: NetworkState(self)
Network.__repr__ = lambda self: "<Network: %d inputs, %d outputs, %d neurons, %d conns>" % (
    self.num_inputs(), self.num_outputs(), self.num_neurons(), self.num_conns())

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


Biped.contacts = lambda self: tuple(_biped_contacts(self))
Biped.contacts.__doc__ = "(right, left) foot contact of the last step, 1 if touching"
Biped.segment_pose = _biped_segment_pose
Biped.com = _biped_com2
Biped.sensors_dict = lambda self: dict(zip(SENSOR_NAMES, self.sensors().tolist()))
Biped.__repr__ = lambda self: "<Biped%s at t = %.4f s>" % (" (trial view)" if self.is_view() else "", self.time())

Controller.new_state = lambda self, scales: ControllerState(self, scales)
Trial.run = lambda self, max_ticks=-1: self.run_to_end(max_ticks)
Trial.run.__doc__ = "Ticks to the end (GIL released) and returns the TrialResult."
TrialResult.termination_str = property(lambda self: self.termination_name())

__all__ = [
    "NeatBipedError", "InvalidArgError", "NoMemError", "IOFailedError", "ParseError", "SchemaError", "VersionError",
    "NotFoundError", "StateError", "UnstableError", "BufferError_", "InternalError",
    "NeatConfig", "NodeInfo", "ConnInfo", "PopStats", "Morphology", "BipedConfig", "ControllerScales", "TrialConfig",
    "TrialResult", "Genome", "Population", "Network", "NetworkState", "Biped", "Controller", "ControllerState",
    "Trial", "status_str", "version", "harness_strength", "termination_str", "dof_name", "segment_name",
    "sensor_name", "live_objects", "raise_status", "run_trial", "controller_inputs", "FEMALE", "MALE", "NUM_SENSORS", "NUM_TARGETS", "NUM_DOFS",
    "NUM_SEGMENTS", "DOF_NAMES", "SEGMENT_NAMES", "SENSOR_NAMES", "TARGET_NAMES",
]
