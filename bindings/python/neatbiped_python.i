/* neatbiped_python.i — the Python module: numpy typemaps, the status -> exception hook, GIL
 * release around long calls, and the keep-alive references of borrowing objects. The classes
 * themselves are declared once, language-neutrally, in bindings/swig/neatbiped.i. */
%module(package="neatbiped") core

%feature("compactdefaultargs");
%feature("kwargs");
%feature("autodoc", "1");

%include "numpy_typemaps.i"

/* Objects without a constructor of their own come only from factories. */
%nodefaultctor nb_swig_genome;
%nodefaultctor nb_morph;
%nodefaultctor nb_node_info;
%nodefaultctor nb_conn_info;
%nodefaultctor nb_pop_stats;
%nodefaultctor nb_trial_result;
%nodefaultctor nb_controller_scales;
%nodefaultctor nb_body_spec;
%nodefaultctor nb_motif_class;
%nodefaultctor nb_motif_stat;
%nodefaultctor nb_motif_result;

/* ------------------------------------------------------------------ status -> exception */
%{
static void nbs_py_raise(void);
%}

/* Every call: clear the per-thread error, run, raise the mapped exception if a status was recorded. */
%exception {
    nbs_clear();
    $action
    if (nbs_failed()) { nbs_py_raise(); SWIG_fail; }
}

/* Long calls run without the GIL, so Python threads evaluate in parallel. */
%define NBS_NOGIL(name)
%exception name {
    nbs_clear();
    Py_BEGIN_ALLOW_THREADS
    $action
    Py_END_ALLOW_THREADS
    if (nbs_failed()) { nbs_py_raise(); SWIG_fail; }
}
%enddef
NBS_NOGIL(nb_swig_pop::nb_swig_pop)
NBS_NOGIL(nb_swig_pop::advance)
NBS_NOGIL(nb_swig_pop::run_trials_into)
NBS_NOGIL(nb_swig_pop::load)
NBS_NOGIL(nb_swig_pop::save)
NBS_NOGIL(nb_swig_pop::to_json)
NBS_NOGIL(nb_swig_pop::from_json)
NBS_NOGIL(nb_swig_ckpt::load)
NBS_NOGIL(nb_swig_ckpt::from_json)
NBS_NOGIL(nb_swig_ckpt::save)
NBS_NOGIL(nb_swig_ckpt::to_json)
NBS_NOGIL(nb_swig_biped::nb_swig_biped)
NBS_NOGIL(nb_swig_biped::step)
NBS_NOGIL(nb_swig_trial::nb_swig_trial)
NBS_NOGIL(nb_swig_trial::tick)
NBS_NOGIL(nb_swig_trial::run_to_end)
NBS_NOGIL(nb_swig_nstate::run_into)
NBS_NOGIL(run_trial)
NBS_NOGIL(motif_analyze)
NBS_NOGIL(motif_pool)
NBS_NOGIL(nb_swig_digraph::census_into)
NBS_NOGIL(nb_swig_novelty::score_into)
NBS_NOGIL(nb_swig_digraph::randomize)
NBS_NOGIL(nb_replay::x_run)

/* ------------------------------------------------------------------ keep-alive of borrowing objects */
%pythonappend nb_swig_ckpt::population %{
    val._parent = self
%}
%pythonappend nb_swig_pop::genome %{
    val._parent = self
%}
%pythonappend nb_swig_trial::biped %{
    val._parent = self
%}
%pythonappend nb_controller::x_net %{
    if val is not None:
        val._parent = self
%}
%pythonappend nb_swig_nstate::nb_swig_nstate %{
    self._parent = args[0] if args else kwargs.get("net")
%}
%pythonappend nb_swig_cstate::nb_swig_cstate %{
    self._parent = args[0] if args else kwargs.get("controller")
%}

/* controller_inputs_layout's flags: True or False each, after the call's result (a list of two). */
%typemap(in, numinputs=0) int *NBS_FLAG_OUT (int flag = 0) { $1 = &flag; }
%typemap(argout) int *NBS_FLAG_OUT { $result = SWIG_Python_AppendOutput($result, PyBool_FromLong(*$1)); }

%include "neatbiped.i"

%{
/* The exception classes live in neatbiped/_errors.py: _BY_STATUS[status] is the class of a status. */
static PyObject *nbs_py_classes;

static void nbs_py_raise(void)
{
    PyObject *cls = NULL;
    int st = (int)nbs_status();
    if (!nbs_py_classes) {
        PyObject *mod = PyImport_ImportModule("neatbiped._errors");
        if (!mod) return;
        nbs_py_classes = PyObject_GetAttrString(mod, "_BY_STATUS");
        Py_DECREF(mod);
        if (!nbs_py_classes) return;
    }
    if (st >= 0 && st < PySequence_Size(nbs_py_classes)) cls = PySequence_GetItem(nbs_py_classes, st);
    if (!cls) { PyErr_Clear(); cls = PySequence_GetItem(nbs_py_classes, NB_ERR_INTERNAL); }
    if (!cls) return;
    PyErr_SetString(cls, nbs_message());
    Py_DECREF(cls);
}
%}

