/* numpy_typemaps.i — Python-only typemaps for the array patterns of bindings/swig/neatbiped.i.
 * Small hand-written equivalents of numpy.i's IN_ARRAY1 / ARGOUT_ARRAY1:
 *   (const double *IN_ARRAY1, int DIM1)      any 1-D sequence or array, converted to float64 (no copy
 *                                            when it already is a C-contiguous float64 array)
 *   double ARGOUT_ARRAY1[ANY]                returns a new float64 array of the fixed size
 *   (double *ARGOUT_ARRAY1, int DIM1|DIM2)   the caller passes the length, returns a new array */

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
%typemap(in) (double *ARGOUT_ARRAY1, int DIMNAME) (PyObject *nbs_out = NULL) {
    long n = PyLong_AsLong($input);
    npy_intp dims[1];
    if (n == -1 && PyErr_Occurred()) SWIG_fail;
    if (n < 0 || n > 1000000000L) { PyErr_Format(PyExc_ValueError, "vector length %ld out of range", n); SWIG_fail; }
    dims[0] = (npy_intp)n;
    nbs_out = PyArray_ZEROS(1, dims, NPY_DOUBLE, 0);
    if (!nbs_out) SWIG_fail;
    $1 = (double *)PyArray_DATA((PyArrayObject *)nbs_out);
    $2 = (int)n;
}
%typemap(argout) (double *ARGOUT_ARRAY1, int DIMNAME) {
    $result = SWIG_Python_AppendOutput($result, nbs_out$argnum);
    nbs_out$argnum = NULL;
}
%typemap(freearg) (double *ARGOUT_ARRAY1, int DIMNAME) { Py_XDECREF(nbs_out$argnum); }
%enddef
NBS_ARGOUT_N(DIM1)
NBS_ARGOUT_N(DIM2)
