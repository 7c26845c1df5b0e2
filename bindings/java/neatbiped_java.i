/* neatbiped_java.i — the Java module (package org.neatbiped): double[]/int[]/long[] typemaps
 * without per-call allocation, the status -> NeatBipedException hook, handles built on
 * NativeHandle (AutoCloseable, Cleaner, reference-counted parents), uint64_t as long. The classes
 * themselves are declared once, language-neutrally, in bindings/swig/neatbiped.i. */
%module NeatBiped

%include "enumtypeunsafe.swg"
%javaconst(1);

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

/* The JNI class loads the native library through the loader (System.loadLibrary, else the copy in the jar). */
%pragma(java) jniclasscode=%{
  static { NativeLoader.load(); }
%}
%pragma(java) moduleclassmodifiers="public final class"

/* ------------------------------------------------------------------ status -> exception */
%{
static void nbs_java_throw(JNIEnv *jenv);
%}
/* The exception is raised after the call, not by an early return: the array typemaps' cleanup
 * (freearg) still runs, and they write outputs back only when no exception is pending. */
%exception {
    nbs_clear();
    $action
    if (nbs_failed()) nbs_java_throw(jenv);
}
%{
/* Vectors up to NBS_JSTACK values are copied through the C stack (no allocation per call). */
#define NBS_JSTACK 64
%}

/* A method called on a closed handle: IllegalStateException instead of a NULL dereference. */
%typemap(check) SWIGTYPE *self %{
    if (!$1) { SWIG_JavaThrowException(jenv, SWIG_JavaIllegalStateException, "$symname: the object is closed"); return $null; }
%}

/* ------------------------------------------------------------------ 64-bit unsigned as long */
%typemap(jni) uint64_t "jlong"
%typemap(jtype) uint64_t "long"
%typemap(jstype) uint64_t "long"
%typemap(in) uint64_t %{ $1 = (uint64_t)$input; %}
%typemap(out) uint64_t %{ $result = (jlong)$1; %}
%typemap(javain) uint64_t "$javainput"
%typemap(javaout) uint64_t { return $jnicall; }

/* ------------------------------------------------------------------ arrays */
/* (const double *IN_ARRAY1, int DIM1): a double[] in, copied to the stack (or heap above 64). */
%define NBS_JARRAY_IN(CTYPE, JNITYPE, JARR, JTYPE, GETREGION, IN, DIM)
%typemap(jni) (const CTYPE *IN, int DIM) #JARR
%typemap(jtype) (const CTYPE *IN, int DIM) #JTYPE "[]"
%typemap(jstype) (const CTYPE *IN, int DIM) #JTYPE "[]"
%typemap(javain) (const CTYPE *IN, int DIM) "$javainput"
%typemap(in) (const CTYPE *IN, int DIM) (CTYPE stackbuf[NBS_JSTACK], CTYPE *heapbuf = NULL) {
    if (!$input) { SWIG_JavaThrowException(jenv, SWIG_JavaNullPointerException, "$symname: array is null"); return $null; }
    $2 = (int)(*jenv)->GetArrayLength(jenv, $input);
    if ($2 <= NBS_JSTACK) $1 = stackbuf;
    else if (!($1 = heapbuf = (CTYPE *)malloc(sizeof(CTYPE) * (size_t)$2))) {
        SWIG_JavaThrowException(jenv, SWIG_JavaOutOfMemoryError, "$symname: out of memory"); return $null;
    }
    if ($2) (*jenv)->GETREGION(jenv, $input, 0, $2, (JNITYPE *)$1);
}
%typemap(freearg) (const CTYPE *IN, int DIM) { free(heapbuf$argnum); }
%enddef
NBS_JARRAY_IN(double, jdouble, jdoubleArray, double, GetDoubleArrayRegion, IN_ARRAY1, DIM1)
NBS_JARRAY_IN(int, jint, jintArray, int, GetIntArrayRegion, IN_IARRAY1, DIM1)

/* (CTYPE *ARGOUT, int DIM): the caller's array is filled (its length is DIM). */
%define NBS_JARRAY_OUT(CTYPE, JNITYPE, JARR, JTYPE, SETREGION, OUT, DIM)
%typemap(jni) (CTYPE *OUT, int DIM) #JARR
%typemap(jtype) (CTYPE *OUT, int DIM) #JTYPE "[]"
%typemap(jstype) (CTYPE *OUT, int DIM) #JTYPE "[]"
%typemap(javain) (CTYPE *OUT, int DIM) "$javainput"
%typemap(in) (CTYPE *OUT, int DIM) (CTYPE stackbuf[NBS_JSTACK], CTYPE *heapbuf = NULL) {
    if (!$input) { SWIG_JavaThrowException(jenv, SWIG_JavaNullPointerException, "$symname: array is null"); return $null; }
    $2 = (int)(*jenv)->GetArrayLength(jenv, $input);
    if ($2 <= NBS_JSTACK) $1 = stackbuf;
    else if (!($1 = heapbuf = (CTYPE *)malloc(sizeof(CTYPE) * (size_t)$2))) {
        SWIG_JavaThrowException(jenv, SWIG_JavaOutOfMemoryError, "$symname: out of memory"); return $null;
    }
}
%typemap(argout) (CTYPE *OUT, int DIM) {
    if ($2 && !(*jenv)->ExceptionCheck(jenv)) (*jenv)->SETREGION(jenv, $input, 0, $2, (const JNITYPE *)$1);
}
%typemap(freearg) (CTYPE *OUT, int DIM) { free(heapbuf$argnum); }
%enddef
NBS_JARRAY_OUT(double, jdouble, jdoubleArray, double, SetDoubleArrayRegion, ARGOUT_ARRAY1, DIM1)
NBS_JARRAY_OUT(double, jdouble, jdoubleArray, double, SetDoubleArrayRegion, ARGOUT_ARRAY1, DIM2)
NBS_JARRAY_OUT(int, jint, jintArray, int, SetIntArrayRegion, ARGOUT_IARRAY1, DIM1)
/* uint64 counts into a long[] (the same 64 bits) */
%typemap(jni) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) "jlongArray"
%typemap(jtype) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) "long[]"
%typemap(jstype) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) "long[]"
%typemap(javain) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) "$javainput"
%typemap(in) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
    if (!$input) { SWIG_JavaThrowException(jenv, SWIG_JavaNullPointerException, "$symname: array is null"); return $null; }
    $2 = (int)(*jenv)->GetArrayLength(jenv, $input);
    if (!($1 = (uint64_t *)malloc(sizeof(uint64_t) * (size_t)($2 ? $2 : 1)))) {
        SWIG_JavaThrowException(jenv, SWIG_JavaOutOfMemoryError, "$symname: out of memory"); return $null;
    }
}
%typemap(argout) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
    if ($2 && !(*jenv)->ExceptionCheck(jenv)) (*jenv)->SetLongArrayRegion(jenv, $input, 0, $2, (const jlong *)$1);
}
%typemap(freearg) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) { free($1); }

/* double ARGOUT_ARRAY1[N]: the caller passes a double[] of at least N values, filled in place. */
%typemap(jni) double ARGOUT_ARRAY1[ANY] "jdoubleArray"
%typemap(jtype) double ARGOUT_ARRAY1[ANY] "double[]"
%typemap(jstype) double ARGOUT_ARRAY1[ANY] "double[]"
%typemap(javain) double ARGOUT_ARRAY1[ANY] "$javainput"
%typemap(in) double ARGOUT_ARRAY1[ANY] (double buf[$1_dim0]) {
    if (!$input || (*jenv)->GetArrayLength(jenv, $input) < $1_dim0) {
        SWIG_JavaThrowException(jenv, SWIG_JavaIllegalArgumentException, "$symname: an output array of at least $1_dim0 values is needed");
        return $null;
    }
    $1 = buf;
}
%typemap(argout) double ARGOUT_ARRAY1[ANY] {
    if (!(*jenv)->ExceptionCheck(jenv)) (*jenv)->SetDoubleArrayRegion(jenv, $input, 0, $1_dim0, (const jdouble *)$1);
}
/* const double IN_ARRAY1[N]: a double[] of exactly N values. */
%typemap(jni) const double IN_ARRAY1[ANY] "jdoubleArray"
%typemap(jtype) const double IN_ARRAY1[ANY] "double[]"
%typemap(jstype) const double IN_ARRAY1[ANY] "double[]"
%typemap(javain) const double IN_ARRAY1[ANY] "$javainput"
%typemap(in) const double IN_ARRAY1[ANY] (double buf[$1_dim0]) {
    if (!$input || (*jenv)->GetArrayLength(jenv, $input) != $1_dim0) {
        SWIG_JavaThrowException(jenv, SWIG_JavaIllegalArgumentException, "$symname: an array of $1_dim0 values is needed");
        return $null;
    }
    (*jenv)->GetDoubleArrayRegion(jenv, $input, 0, $1_dim0, (jdouble *)buf);
    $1 = buf;
}

/* Sequences of handles: the Java side passes their pointers (NativeHandle.ptrs, which refuses a
 * closed one) and keeps the objects reachable until the call returns. */
%define NBS_JHANDLES(CTYPE, JCLASS, IN, NUM)
%typemap(jni) (const CTYPE *const *IN, int NUM) "jlongArray"
%typemap(jtype) (const CTYPE *const *IN, int NUM) "long[]"
%typemap(jstype) (const CTYPE *const *IN, int NUM) #JCLASS "[]"
%typemap(javain, post="      java.lang.ref.Reference.reachabilityFence($javainput);") (const CTYPE *const *IN, int NUM) "NativeHandle.ptrs($javainput)"
%typemap(in) (const CTYPE *const *IN, int NUM) {
    jlong *p;
    int i;
    if (!$input) { SWIG_JavaThrowException(jenv, SWIG_JavaNullPointerException, "$symname: array is null"); return $null; }
    $2 = (int)(*jenv)->GetArrayLength(jenv, $input);
    $1 = ($1_ltype)calloc((size_t)($2 ? $2 : 1), sizeof(CTYPE *));
    p = (*jenv)->GetLongArrayElements(jenv, $input, NULL);
    if (!$1 || !p) { free((void *)$1); SWIG_JavaThrowException(jenv, SWIG_JavaOutOfMemoryError, "$symname: out of memory"); return $null; }
    for (i = 0; i < $2; i++) ((const CTYPE **)$1)[i] = (const CTYPE *)(intptr_t)p[i];
    (*jenv)->ReleaseLongArrayElements(jenv, $input, p, JNI_ABORT);
}
%typemap(freearg) (const CTYPE *const *IN, int NUM) { free((void *)$1); }
%enddef
NBS_JHANDLES(nb_motif_result, MotifResult, IN_RESULTS, NUM_RESULTS)
NBS_JHANDLES(nb_replay, Replay, IN_REPLAYS, NUM_REPLAYS)

%include <typemaps.i>

/* ------------------------------------------------------------------ handles */
/* Every proxy class extends NativeHandle: close() is idempotent (and AutoCloseable), a Cleaner
 * frees what was not closed, and the C object is freed exactly once, after every child
 * (genome views, a trial's biped, network states, ...) is gone. No finalize(). */
%typemap(javabase) SWIGTYPE "NativeHandle"
%typemap(javafinalize) SWIGTYPE ""
%typemap(javabody) SWIGTYPE %{
  protected $javaclassname(long cPtr, boolean cMemoryOwn) {
    super(cPtr, cMemoryOwn ? $imclassname::delete_$javaclassname : null, "$javaclassname");
  }

  protected static long getCPtr($javaclassname obj) {
    return obj == null ? 0 : obj.livePtr();
  }
%}
%typemap(javadestruct, methodname="close", methodmodifiers="public") SWIGTYPE {
    super.close();
  }

/* Children keep their parents' C objects alive (and are closed before them). */
%typemap(javaout) nb_swig_genome *nb_swig_pop::genome { return adopt(new Genome($jnicall, true)); }
%typemap(javaout) nb_swig_pop *nb_swig_ckpt::population { return adopt(new Population($jnicall, true)); }
%typemap(javaout) nb_swig_biped *nb_swig_trial::biped { return adopt(new Biped($jnicall, true)); }
%typemap(javaout) const nb_net *nb_controller::x_net {
    long cPtr = $jnicall;
    return cPtr == 0 ? null : adopt(new Network(cPtr, false));
  }
%typemap(javaout) nb_biped_config *biped {
    long cPtr = $jnicall;
    return cPtr == 0 ? null : adopt(new BipedConfig(cPtr, false));
  }
%typemap(javaconstruct) struct nb_swig_nstate { this($imcall, true); parent(net); }
%typemap(javaconstruct) struct nb_swig_cstate { this($imcall, true); parent(controller); }

/* ------------------------------------------------------------------ Java names */
/* Methods and fields in lowerCamelCase (runTrial, setFitness, getDistanceM), classes in
 * UpperCamelCase (the enums' classes too: Status, Termination, ...). Only here: Python and Lua keep
 * the neutral interface's names. The neutral file strips the x_ prefix of some %extend members
 * after these generic rules, and a later rule wins, so those of two or more words are named here
 * (an explicit name beats every pattern). */
%rename("%(lowercamelcase)s", %$isfunction) "";
%rename("%(lowercamelcase)s", %$isvariable) "";
%rename(compiledSize) x_compiled_size;
%rename(exportMjcf) x_export_mjcf;
%rename(fromJson) x_from_json;
%rename(fromMeasures) x_from_measures;
%rename(fromName) x_from_name;
%rename(fromPercentiles) x_from_percentiles;
%rename(hasEdge) x_has_edge;
%rename(inDegree) x_in_degree;
%rename(morphName) x_morph_name;
%rename(numConns) x_num_conns;
%rename(numEdges) x_num_edges;
%rename(numFrames) x_num_frames;
%rename(numInputs) x_num_inputs;
%rename(numMotifs) x_num_motifs;
%rename(numMutual) x_num_mutual;
%rename(numNeurons) x_num_neurons;
%rename(numNodes) x_num_nodes;
%rename(numOutputs) x_num_outputs;
%rename(numRandom) x_num_random;
%rename(outDegree) x_out_degree;
%rename(stateSize) x_state_size;
%rename(toHtml) x_to_html;
%rename(toJson) x_to_json;
%rename(forGeneration) nb_trial_config::x_for_generation;
%rename(forJudge) nb_trial_config::x_for_judge;
%rename(writeHtml) x_write_html;
%rename(Sex) nb_sex;
%rename(Segment) nb_segment;
%rename(Dof) nb_dof;
%rename(Ctrl) nb_ctrl;
%rename(Status) nb_status;
%rename(ExportPrecision) nb_export_precision;
%rename(MotifNull) nb_motif_null;
%rename(NodeKind) nb_node_kind;
%rename(DistanceOf) nb_distance_of;
%rename(Termination) nb_termination;
%rename(NetOptions) nb_net_options;

/* controller_inputs_layout: Java has controllerInputsLayout (below), a ControllerInputsLayout record. */
%ignore controller_inputs_layout;
%ignore controller_inputs_layout_gated;
%typemap(in, numinputs=0) int *NBS_FLAG_OUT (int flag = 0) { $1 = &flag; }

%include "neatbiped.i"

/* The layout as two bits for controllerInputsLayout: bit 0 the clock, bit 1 the vestibular sense. */
%javamethodmodifiers controller_inputs_layout_bits "private";
%javamethodmodifiers controller_inputs_layout_gated_bits "private";
%inline %{
int controller_inputs_layout_bits(int num_inputs)
{
    int c = 0, v = 0;
    controller_inputs_layout(num_inputs, &c, &v);
    return c | v << 1;
}
int controller_inputs_layout_gated_bits(int num_inputs)
{
    int c = 0, v = 0, q = 0;
    controller_inputs_layout_gated(num_inputs, &c, &v, &q);
    return c | v << 1 | q << 2;
}
%}
%pragma(java) modulecode=%{
  /** Which of the clock and the vestibular sense a controller genome of {@code numInputs} inputs has
   *  (nb_controller_inputs_layout): 11 neither, 13 the clock, 14 the vestibular sense, 16 both. Throws
   *  NeatBipedException (NB_ERR_INVALID_ARG, naming the count) for any other count. */
  public static ControllerInputsLayout controllerInputsLayout(int numInputs) {
    int bits = controllerInputsLayoutBits(numInputs);
    return new ControllerInputsLayout((bits & 1) != 0, (bits & 2) != 0);
  }
  /** As controllerInputsLayout, for any layout, gated inputs included (nb_controller_inputs_layout_gated):
   *  {clock, vestibular sense, gated inputs}. Throws NeatBipedException (NB_ERR_INVALID_ARG) for a count that is
   *  no layout. */
  public static boolean[] controllerInputsLayoutGated(int numInputs) {
    int bits = controllerInputsLayoutGatedBits(numInputs);
    return new boolean[] {(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0};
  }
%}

%{
static void nbs_java_throw(JNIEnv *jenv)
{
    jclass cls;
    jmethodID ctor;
    jstring name, msg;
    jobject ex;
    nb_status s = nbs_status();
    const char *nm = nb_status_name(s);
    if ((*jenv)->ExceptionCheck(jenv)) return;
    cls = (*jenv)->FindClass(jenv, "org/neatbiped/NeatBipedException");
    if (!cls) return;
    ctor = (*jenv)->GetMethodID(jenv, cls, "<init>", "(ILjava/lang/String;Ljava/lang/String;)V");
    if (!ctor) return;
    {   /* the enum constant's name, as in the other languages: "parse" -> "NB_ERR_PARSE" */
        char buf[64];
        size_t i, n;
        if (!nm) nm = "internal";
        n = (size_t)snprintf(buf, sizeof buf, s == NB_OK ? "NB_%s" : "NB_ERR_%s", nm);
        for (i = 0; i < n && i < sizeof buf; i++) if (buf[i] >= 'a' && buf[i] <= 'z') buf[i] = (char)(buf[i] - 'a' + 'A');
        name = (*jenv)->NewStringUTF(jenv, buf);
    }
    msg = (*jenv)->NewStringUTF(jenv, nbs_message());
    if (!name || !msg) return;
    ex = (*jenv)->NewObject(jenv, cls, ctor, (jint)s, name, msg);
    if (ex) (*jenv)->Throw(jenv, (jthrowable)ex);
}
%}
