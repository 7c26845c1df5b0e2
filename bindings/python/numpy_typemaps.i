/* numpy_typemaps.i — Python-only typemaps for the array patterns of bindings/swig/neatbiped.i.
 * Small hand-written equivalents of numpy.i's IN_ARRAY1 / ARGOUT_ARRAY1:
 *   (const double *IN_ARRAY1, int DIM1)      any 1-D sequence or array, converted to float64 (no copy
 *                                            when it already is a C-contiguous float64 array)
 *   double ARGOUT_ARRAY1[ANY]                returns a new float64 array of the fixed size
 *   (double *ARGOUT_ARRAY1, int DIM1|DIM2)   the caller passes the length, returns a new array
 *   (int *ARGOUT_IARRAY1, int DIM1), (uint64_t *ARGOUT_U64ARRAY1, int DIM1)   the same, intc / uint64
 *   (const int *IN_IARRAY1, int DIM1)        a 1-D int vector in
 *   (const nb_motif_result *const *IN_RESULTS, int NUM_RESULTS)   a sequence of MotifResult
 *   (const nb_replay *const *IN_REPLAYS, int NUM_REPLAYS)   a sequence of Replay */

%{
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
%}

%init %{
    import_array();
%}

%typemap(in) (const double *IN_ARRAY1, int DIM1) (PyArrayObject *nbs_in = NULL) {
    nbs_in = (PyArrayObject *)PyArray_FROMANY($input, NPY_DOUBLE, 1, 1, NPY_ARRAY_IN_ARRAY);
    if (!nbs_in) SWIG_fail;
    if (PyArray_DIM(nbs_in, 0) > 1000000000) { PyErr_SetString(PyExc_ValueError, "vector too long"); SWIG_fail; }
    $1 = (double *)PyArray_DATA(nbs_in);
    $2 = (int)PyArray_DIM(nbs_in, 0);
}
%typemap(freearg) (const double *IN_ARRAY1, int DIM1) { Py_XDECREF(nbs_in$argnum); }
%typemap(typecheck, precedence=SWIG_TYPECHECK_DOUBLE_ARRAY) (const double *IN_ARRAY1, int DIM1) {
    $1 = PyArray_Check($input) || PySequence_Check($input);
}

%typemap(in, numinputs=0) double ARGOUT_ARRAY1[ANY] (PyObject *nbs_out = NULL) {
    npy_intp dims[1] = { $1_dim0 };
    nbs_out = PyArray_ZEROS(1, dims, NPY_DOUBLE, 0);
    if (!nbs_out) SWIG_fail;
    $1 = (double *)PyArray_DATA((PyArrayObject *)nbs_out);
}
%typemap(argout) double ARGOUT_ARRAY1[ANY] {
    $result = SWIG_Python_AppendOutput($result, nbs_out$argnum);
    nbs_out$argnum = NULL;
}
%typemap(freearg) double ARGOUT_ARRAY1[ANY] { Py_XDECREF(nbs_out$argnum); }

%define NBS_ARGOUT_N(DIMNAME)
NBS_ARGOUT_T(double, ARGOUT_ARRAY1, NPY_DOUBLE, DIMNAME)
%enddef

/* (CTYPE *NAME, int DIMNAME): the caller passes the length, the call returns a new array of NPYTYPE. */
%define NBS_ARGOUT_T(CTYPE, NAME, NPYTYPE, DIMNAME)
%typemap(in) (CTYPE *NAME, int DIMNAME) (PyObject *nbs_out = NULL) {
    long n = PyLong_AsLong($input);
    npy_intp dims[1];
    if (n == -1 && PyErr_Occurred()) SWIG_fail;
    if (n < 0 || n > 1000000000L) { PyErr_Format(PyExc_ValueError, "vector length %ld out of range", n); SWIG_fail; }
    dims[0] = (npy_intp)n;
    nbs_out = PyArray_ZEROS(1, dims, NPYTYPE, 0);
    if (!nbs_out) SWIG_fail;
    $1 = (CTYPE *)PyArray_DATA((PyArrayObject *)nbs_out);
    $2 = (int)n;
}
%typemap(argout) (CTYPE *NAME, int DIMNAME) {
    $result = SWIG_Python_AppendOutput($result, nbs_out$argnum);
    nbs_out$argnum = NULL;
}
%typemap(freearg) (CTYPE *NAME, int DIMNAME) { Py_XDECREF(nbs_out$argnum); }
%enddef
NBS_ARGOUT_N(DIM1)
NBS_ARGOUT_N(DIM2)
NBS_ARGOUT_T(int, ARGOUT_IARRAY1, NPY_INT, DIM1)
NBS_ARGOUT_T(uint64_t, ARGOUT_U64ARRAY1, NPY_UINT64, DIM1)

/* (const int *IN_IARRAY1, int DIM1): any 1-D sequence of ints or int array that converts safely
 * to C int (no copy when it already is a C-contiguous intc array). */
%typemap(in) (const int *IN_IARRAY1, int DIM1) (PyArrayObject *nbs_in = NULL) {
    nbs_in = (PyArrayObject *)PyArray_FROMANY($input, NPY_INT, 1, 1, NPY_ARRAY_IN_ARRAY);
    if (!nbs_in) SWIG_fail;
    if (PyArray_DIM(nbs_in, 0) > 1000000000) { PyErr_SetString(PyExc_ValueError, "vector too long"); SWIG_fail; }
    $1 = (int *)PyArray_DATA(nbs_in);
    $2 = (int)PyArray_DIM(nbs_in, 0);
}
%typemap(freearg) (const int *IN_IARRAY1, int DIM1) { Py_XDECREF(nbs_in$argnum); }

/* (const T *const *IN_NAME, int NUM_NAME): a sequence of handle objects of class PYNAME (None
 * becomes NULL, which the library refuses by index). The sequence is copied into a tuple that holds
 * every object for the duration of the call (the GIL may be released meanwhile). Used for
 * (const nb_motif_result *const *IN_RESULTS, int NUM_RESULTS) and
 * (const nb_replay *const *IN_REPLAYS, int NUM_REPLAYS). */
%define NBS_HANDLE_SEQUENCE(T, IN_NAME, NUM_NAME, PYNAME)
%typemap(in) (const T *const *IN_NAME, int NUM_NAME) (PyObject *nbs_tuple = NULL, T **nbs_list = NULL) {
    Py_ssize_t nbs_i, nbs_n;
    if (PyUnicode_Check($input) || !PySequence_Check($input)) {
        PyErr_SetString(PyExc_TypeError, "expected a sequence of " PYNAME);
        SWIG_fail;
    }
    nbs_tuple = PySequence_Tuple($input);
    if (!nbs_tuple) SWIG_fail;
    nbs_n = PyTuple_GET_SIZE(nbs_tuple);
    if (nbs_n > 1000000) { PyErr_SetString(PyExc_ValueError, "too many objects in the sequence"); SWIG_fail; }
    nbs_list = (T **)calloc((size_t)(nbs_n ? nbs_n : 1), sizeof *nbs_list);
    if (!nbs_list) { PyErr_NoMemory(); SWIG_fail; }
    for (nbs_i = 0; nbs_i < nbs_n; nbs_i++) {
        void *nbs_p = NULL;
        int nbs_res = SWIG_ConvertPtr(PyTuple_GET_ITEM(nbs_tuple, nbs_i), &nbs_p, $descriptor(T *), 0);
        if (!SWIG_IsOK(nbs_res)) {
            PyErr_Format(PyExc_TypeError, "item %zd is a %s, not a " PYNAME, nbs_i,
                         Py_TYPE(PyTuple_GET_ITEM(nbs_tuple, nbs_i))->tp_name);
            SWIG_fail;
        }
        nbs_list[nbs_i] = (T *)nbs_p;
    }
    $1 = ($1_ltype)nbs_list;
    $2 = (int)nbs_n;
}
%typemap(freearg) (const T *const *IN_NAME, int NUM_NAME) {
    free(nbs_list$argnum);
    Py_XDECREF(nbs_tuple$argnum);
}
%enddef
NBS_HANDLE_SEQUENCE(nb_motif_result, IN_RESULTS, NUM_RESULTS, "MotifResult")
NBS_HANDLE_SEQUENCE(nb_replay, IN_REPLAYS, NUM_REPLAYS, "Replay")
