/* neatbiped_lua.i — the Lua 5.4 module (require "neatbiped"): table typemaps for vectors, the
 * status -> Lua error hook (an error object with status, name and message), uint64_t as a Lua
 * integer, and the lifetime of handles: __gc and __close free the C object once, a child (a
 * Population's genome view, a Trial's biped, a Network's state, ...) keeps its parent alive, and
 * closing a parent with live children frees it after the last of them. The classes themselves are
 * declared once, language-neutrally, in bindings/swig/neatbiped.i. */
%module neatbiped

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

%{
static void nbs_lua_push_error(lua_State *L);
static void nbs_lua_adopt(lua_State *L, int parent, int child);
/* Vectors up to NBS_LSTACK values go through the C stack. */
#define NBS_LSTACK 64
%}

/* ------------------------------------------------------------------ status -> error */
%exception {
    nbs_clear();
    $action
    if (nbs_failed()) { nbs_lua_push_error(L); SWIG_fail; }
}

/* A method called on a closed handle raises instead of dereferencing NULL. */
%typemap(check) SWIGTYPE *self %{
    if (!$1) { lua_pushstring(L, "$symname: the object is closed"); SWIG_fail; }
%}

/* ------------------------------------------------------------------ 64-bit unsigned as an integer */
%typemap(in, checkfn="lua_isnumber") uint64_t %{
    if (lua_isinteger(L, $input)) $1 = (uint64_t)lua_tointeger(L, $input);
    else {
        lua_Number v = lua_tonumber(L, $input);
        if (!(v >= 0 && v < 18446744073709551616.0) || v != (lua_Number)(uint64_t)v) {
            lua_pushfstring(L, "$symname: argument $argnum must be an integer in [0, 2^64)"); SWIG_fail;
        }
        $1 = (uint64_t)v;
    }
%}
%typemap(out) uint64_t %{ lua_pushinteger(L, (lua_Integer)$1); SWIG_arg++; %}

/* Integers come back as Lua integers (215, not 215.0). */
%typemap(out) int, long, short, unsigned int, unsigned long, unsigned short, size_t, int64_t, long long
%{ lua_pushinteger(L, (lua_Integer)$1); SWIG_arg++; %}

/* ------------------------------------------------------------------ vectors as tables */

%define NBS_LUA_IN(CTYPE, IN, DIM, READ)
%typemap(in, checkfn="lua_istable") (const CTYPE *IN, int DIM) (CTYPE stackbuf[NBS_LSTACK], CTYPE *heapbuf = NULL) {
    $2 = (int)lua_rawlen(L, $input);
    if ($2 <= NBS_LSTACK) $1 = stackbuf;
    else if (!($1 = heapbuf = (CTYPE *)malloc(sizeof(CTYPE) * (size_t)$2))) { lua_pushstring(L, "$symname: out of memory"); SWIG_fail; }
    if (READ(L, $input, $1, $2, "$symname")) { nbs_lua_push_error(L); SWIG_fail; }
}
%typemap(freearg) (const CTYPE *IN, int DIM) { free(heapbuf$argnum); }
%enddef
NBS_LUA_IN(double, IN_ARRAY1, DIM1, nbs_lua_read_doubles)
NBS_LUA_IN(int, IN_IARRAY1, DIM1, nbs_lua_read_ints)

/* (double *ARGOUT_ARRAY1, int DIM): the caller passes the length, or a table to fill (and reuse). */
%define NBS_LUA_OUT(OUT, DIM)
%typemap(in, checkfn="nbs_lua_len_or_table") (double *OUT, int DIM) (double stackbuf[NBS_LSTACK], double *heapbuf = NULL) {
    $2 = lua_istable(L, $input) ? (int)lua_rawlen(L, $input) : (int)lua_tointeger(L, $input);
    if ($2 < 0) { lua_pushstring(L, "$symname: negative length"); SWIG_fail; }
    if ($2 <= NBS_LSTACK) $1 = stackbuf;
    else if (!($1 = heapbuf = (double *)malloc(sizeof(double) * (size_t)$2))) { lua_pushstring(L, "$symname: out of memory"); SWIG_fail; }
}
%typemap(argout) (double *OUT, int DIM) { nbs_lua_push_doubles(L, $input, $1, $2); SWIG_arg++; }
%typemap(freearg) (double *OUT, int DIM) { free(heapbuf$argnum); }
%enddef
NBS_LUA_OUT(ARGOUT_ARRAY1, DIM1)
NBS_LUA_OUT(ARGOUT_ARRAY1, DIM2)

%typemap(in, checkfn="nbs_lua_len_or_table") (int *ARGOUT_IARRAY1, int DIM1) {
    $2 = lua_istable(L, $input) ? (int)lua_rawlen(L, $input) : (int)lua_tointeger(L, $input);
    if ($2 < 0 || !($1 = (int *)malloc(sizeof(int) * (size_t)($2 ? $2 : 1)))) { lua_pushstring(L, "$symname: bad length or out of memory"); SWIG_fail; }
}
%typemap(argout) (int *ARGOUT_IARRAY1, int DIM1) {
    int i_;
    if (lua_istable(L, $input)) lua_pushvalue(L, $input); else lua_createtable(L, $2, 0);
    for (i_ = 0; i_ < $2; i_++) { lua_pushinteger(L, $1[i_]); lua_rawseti(L, -2, i_ + 1); }
    SWIG_arg++;
}
%typemap(freearg) (int *ARGOUT_IARRAY1, int DIM1) { free($1); }
%typemap(in, checkfn="nbs_lua_len_or_table") (uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
    $2 = lua_istable(L, $input) ? (int)lua_rawlen(L, $input) : (int)lua_tointeger(L, $input);
    if ($2 < 0 || !($1 = (uint64_t *)malloc(sizeof(uint64_t) * (size_t)($2 ? $2 : 1)))) { lua_pushstring(L, "$symname: bad length or out of memory"); SWIG_fail; }
}
%typemap(argout) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) {
    int i_;
    if (lua_istable(L, $input)) lua_pushvalue(L, $input); else lua_createtable(L, $2, 0);
    for (i_ = 0; i_ < $2; i_++) { lua_pushinteger(L, (lua_Integer)$1[i_]); lua_rawseti(L, -2, i_ + 1); }
    SWIG_arg++;
}
%typemap(freearg) (uint64_t *ARGOUT_U64ARRAY1, int DIM1) { free($1); }

/* double ARGOUT_ARRAY1[N]: a new table of N values (ControllerState:step, Biped:sensors, ...). */
%typemap(in, numinputs=0) double ARGOUT_ARRAY1[ANY] (double buf[$1_dim0]) { $1 = buf; }
%typemap(argout) double ARGOUT_ARRAY1[ANY] { nbs_lua_push_doubles(L, 0, $1, $1_dim0); SWIG_arg++; }
/* const double IN_ARRAY1[N]: a table of exactly N numbers. */
%typemap(in, checkfn="lua_istable") const double IN_ARRAY1[ANY] (double buf[$1_dim0]) {
    if ((int)lua_rawlen(L, $input) != $1_dim0) { lua_pushfstring(L, "$symname: a table of %d values is needed", $1_dim0); SWIG_fail; }
    if (nbs_lua_read_doubles(L, $input, buf, $1_dim0, "$symname")) { nbs_lua_push_error(L); SWIG_fail; }
    $1 = buf;
}

/* Sequences of handles: a table of objects (each kept alive by the table during the call). */
%define NBS_LUA_HANDLES(CTYPE, IN, NUM)
%typemap(in, checkfn="lua_istable") (const CTYPE *const *IN, int NUM) {
    int i_;
    $2 = (int)lua_rawlen(L, $input);
    $1 = ($1_ltype)calloc((size_t)($2 ? $2 : 1), sizeof(CTYPE *));
    if (!$1) { lua_pushstring(L, "$symname: out of memory"); SWIG_fail; }
    for (i_ = 0; i_ < $2; i_++) {
        void *p_ = NULL;
        lua_rawgeti(L, $input, i_ + 1);
        if (!lua_isnil(L, -1) && !SWIG_IsOK(SWIG_ConvertPtr(L, -1, &p_, $descriptor(CTYPE *), 0))) {
            lua_pop(L, 1);
            lua_pushfstring(L, "$symname: element %d is not a " #CTYPE, i_ + 1);
            SWIG_fail;
        }
        lua_pop(L, 1);
        ((const CTYPE **)$1)[i_] = (const CTYPE *)p_;
    }
}
%typemap(freearg) (const CTYPE *const *IN, int NUM) { free((void *)$1); }
%enddef
NBS_LUA_HANDLES(nb_motif_result, IN_RESULTS, NUM_RESULTS)
NBS_LUA_HANDLES(nb_replay, IN_REPLAYS, NUM_REPLAYS)

%include <typemaps.i>

/* ------------------------------------------------------------------ children keep their parents */
%typemap(out) nb_swig_genome *nb_swig_pop::genome { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) nb_swig_pop *nb_swig_ckpt::population { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) nb_swig_biped *nb_swig_trial::biped { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) const nb_net *nb_controller::x_net { SWIG_NewPointerObj(L, (void *)$1, $1_descriptor, 0); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) nb_biped_config *biped { SWIG_NewPointerObj(L, $1, $1_descriptor, 0); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) nb_swig_nstate * { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) nb_swig_cstate * { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
/* The constructors' result type is "struct nb_swig_cstate *" to SWIG (the typedef is C-only), which
 * the lines above do not match: without these a ControllerState or NetworkState did not keep its
 * Controller or Network, and used it after the collector had freed it. */
%typemap(out) struct nb_swig_nstate * { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }
%typemap(out) struct nb_swig_cstate * { SWIG_NewPointerObj(L, $1, $1_descriptor, 1); SWIG_arg++; nbs_lua_adopt(L, 1, -1); }

/* ControllerState:step(sensors, out): the 7 targets written into the caller's table out (returned),
 * with no allocation per call once out holds 7 values; step(sensors) still returns a new table. */
%typemap(in, checkfn="lua_istable") double *NBS_LUA_TARGETS_OUT (double buf[NB_CTRL_COUNT]) { $1 = buf; }
%typemap(argout) double *NBS_LUA_TARGETS_OUT {
    if (!nbs_failed()) { nbs_lua_push_doubles(L, $input, $1, NB_CTRL_COUNT); SWIG_arg++; }
}
%typemap(typecheck) double *NBS_LUA_TARGETS_OUT "$1 = lua_istable(L, $input);"
%typemap(typecheck) (const double *IN_ARRAY1, int DIM1) "$1 = lua_istable(L, $input);"
%extend nb_swig_cstate {
    /// One control tick into out (a table, filled with the 7 targets and returned).
    void step(const double *IN_ARRAY1, int DIM1, double *NBS_LUA_TARGETS_OUT) {
        nb_biped_sensors s;
        if (nbs_sensors_from_array(IN_ARRAY1, DIM1, &s)) return;
        if (nb_controller_step($self->st, &s, NBS_LUA_TARGETS_OUT, NBS_MSG) != NB_OK)
            nbs_fail(NB_ERR_INVALID_ARG, "ControllerState.step: non-finite sensor value (state unchanged)");
    }
}

/* controller_inputs_layout's flags: two booleans returned (local clock, vestibular = ...). */
%typemap(in, numinputs=0) int *NBS_FLAG_OUT (int flag = 0) { $1 = &flag; }
%typemap(argout) int *NBS_FLAG_OUT { lua_pushboolean(L, *$1); SWIG_arg++; }

%include "neatbiped.i"

%{
/* Reads table idx (a sequence of numbers) into buf (n values); 0, or 1 with an error recorded. */
static int nbs_lua_read_doubles(lua_State *L, int idx, double *buf, int n, const char *fn)
{
    int i;
    for (i = 0; i < n; i++) {
        int isnum;
        lua_rawgeti(L, idx, i + 1);
        buf[i] = (double)lua_tonumberx(L, -1, &isnum);
        lua_pop(L, 1);
        if (!isnum) return nbs_fail(NB_ERR_INVALID_ARG, "%s: element %d of the table is not a number", fn, i + 1);
    }
    return 0;
}
static int nbs_lua_read_ints(lua_State *L, int idx, int *buf, int n, const char *fn)
{
    int i;
    for (i = 0; i < n; i++) {
        int isnum;
        lua_rawgeti(L, idx, i + 1);
        buf[i] = (int)lua_tointegerx(L, -1, &isnum);
        lua_pop(L, 1);
        if (!isnum) return nbs_fail(NB_ERR_INVALID_ARG, "%s: element %d of the table is not an integer", fn, i + 1);
    }
    return 0;
}
/* A table of n values: the one at idx (filled; its length set to n) when idx is a table, else a new one. */
static void nbs_lua_push_doubles(lua_State *L, int idx, const double *v, int n)
{
    int i;
    if (idx && lua_istable(L, idx)) lua_pushvalue(L, idx);
    else lua_createtable(L, n, 0);
    for (i = 0; i < n; i++) { lua_pushnumber(L, v[i]); lua_rawseti(L, -2, i + 1); }
}
static int nbs_lua_len_or_table(lua_State *L, int idx) { return lua_istable(L, idx) || lua_isinteger(L, idx); }
%}

%{
/* ------------------------------------------------------------------ errors */
/* The error object: a table {status = 4, name = "NB_ERR_PARSE", message = "..."} whose
 * tostring is "NB_ERR_PARSE: message". */
static int nbs_lua_error_tostring(lua_State *L)
{
    lua_getfield(L, 1, "name");
    lua_pushstring(L, ": ");
    lua_getfield(L, 1, "message");
    lua_concat(L, 3);
    return 1;
}
static void nbs_lua_push_error(lua_State *L)
{
    char buf[64];
    size_t i, n;
    nb_status s = nbs_status();
    const char *nm = nb_status_name(s);
    n = (size_t)snprintf(buf, sizeof buf, s == NB_OK ? "NB_%s" : "NB_ERR_%s", nm ? nm : "internal");
    for (i = 0; i < n && i < sizeof buf; i++) if (buf[i] >= 'a' && buf[i] <= 'z') buf[i] = (char)(buf[i] - 'a' + 'A');
    lua_createtable(L, 0, 3);
    lua_pushinteger(L, (lua_Integer)s);
    lua_setfield(L, -2, "status");
    lua_pushstring(L, buf);
    lua_setfield(L, -2, "name");
    lua_pushstring(L, nbs_message());
    lua_setfield(L, -2, "message");
    if (luaL_newmetatable(L, "neatbiped.Error")) {
        lua_pushcfunction(L, nbs_lua_error_tostring);
        lua_setfield(L, -2, "__tostring");
    }
    lua_setmetatable(L, -2);
}

/* ------------------------------------------------------------------ lifetime */
/* Registry tables: NBS_CHILDREN[parent userdata] = live children; NBS_PENDING[parent userdata] =
 * the C pointer of a parent released (closed or collected) while children were alive. */
#define NBS_CHILDREN "neatbiped.children"
#define NBS_PENDING "neatbiped.pending"

static void nbs_lua_regtable(lua_State *L, const char *name)
{
    if (lua_getfield(L, LUA_REGISTRYINDEX, name) != LUA_TTABLE) {
        lua_pop(L, 1);
        lua_newtable(L);
        lua_pushvalue(L, -1);
        lua_setfield(L, LUA_REGISTRYINDEX, name);
    }
}

static void nbs_lua_destroy(swig_type_info *t, void *p)
{
    swig_lua_class *c = t ? (swig_lua_class *)t->clientdata : NULL;
    if (p && c && c->destructor) c->destructor(p);
}

/* child (a userdata) keeps parent (a userdata) in its user value and counts in NBS_CHILDREN. */
static void nbs_lua_adopt(lua_State *L, int parent, int child)
{
    lua_Integer n;
    parent = lua_absindex(L, parent);
    child = lua_absindex(L, child);
    if (!lua_isuserdata(L, child) || !lua_isuserdata(L, parent)) return;
    lua_pushvalue(L, parent);
    lua_setiuservalue(L, child, 1);
    nbs_lua_regtable(L, NBS_CHILDREN);
    lua_pushvalue(L, parent);
    lua_rawget(L, -2);
    n = lua_tointeger(L, -1);
    lua_pop(L, 1);
    lua_pushvalue(L, parent);
    lua_pushinteger(L, n + 1);
    lua_rawset(L, -3);
    lua_pop(L, 1);
}

static void nbs_lua_release(lua_State *L, int idx);

/* Frees a parent whose release was pending, once its last child is gone. */
static void nbs_lua_child_gone(lua_State *L, int parent)
{
    lua_Integer n;
    parent = lua_absindex(L, parent);
    nbs_lua_regtable(L, NBS_CHILDREN);
    lua_pushvalue(L, parent);
    lua_rawget(L, -2);
    n = lua_tointeger(L, -1) - 1;
    lua_pop(L, 1);
    lua_pushvalue(L, parent);
    if (n > 0) lua_pushinteger(L, n); else lua_pushnil(L);
    lua_rawset(L, -3);
    lua_pop(L, 1);
    if (n > 0) return;
    nbs_lua_regtable(L, NBS_PENDING);
    lua_pushvalue(L, parent);
    lua_rawget(L, -2);
    if (lua_islightuserdata(L, -1)) {
        swig_lua_userdata *u = (swig_lua_userdata *)lua_touserdata(L, parent);
        void *p = lua_touserdata(L, -1);
        lua_pop(L, 1);
        lua_pushvalue(L, parent);
        lua_pushnil(L);
        lua_rawset(L, -3);
        lua_pop(L, 1);
        nbs_lua_destroy(u->type, p);
        nbs_lua_release(L, parent);   /* and its own parent */
        return;
    }
    lua_pop(L, 2);
}

/* The parent a child holds: released once (the user value is cleared). */
static void nbs_lua_release(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    if (lua_getiuservalue(L, idx, 1) == LUA_TUSERDATA) {
        lua_pushnil(L);
        lua_setiuservalue(L, idx, 1);
        nbs_lua_child_gone(L, -1);
    }
    lua_pop(L, 1);
}

/* __gc and __close: the object's own reference. Freed now, or, with children alive, after the last. */
static int nbs_lua_free(lua_State *L)
{
    swig_lua_userdata *u = (swig_lua_userdata *)lua_touserdata(L, 1);
    void *p;
    int own, pending;
    if (!u || !u->ptr) return 0;
    p = u->ptr;
    own = u->own;
    u->ptr = NULL;
    u->own = 0;
    nbs_lua_regtable(L, NBS_CHILDREN);
    lua_pushvalue(L, 1);
    lua_rawget(L, -2);
    pending = lua_tointeger(L, -1) > 0;
    lua_pop(L, 2);
    if (pending) {
        if (own) {
            nbs_lua_regtable(L, NBS_PENDING);
            lua_pushvalue(L, 1);
            lua_pushlightuserdata(L, p);
            lua_rawset(L, -3);
            lua_pop(L, 1);
        }
        return 0;                     /* its parent is released with it, later */
    }
    if (own) nbs_lua_destroy(u->type, p);
    nbs_lua_release(L, 1);
    return 0;
}

/* x:close(): the same as leaving a <close> scope. */
static int nbs_lua_is_closed(lua_State *L)
{
    swig_lua_userdata *u = (swig_lua_userdata *)lua_touserdata(L, 1);
    lua_pushboolean(L, !u || !u->ptr);
    return 1;
}

/* Every class: __gc and __close free once; :close() and :is_closed() too. */
static void nbs_lua_install_lifetime(lua_State *L)
{
    size_t i;
    for (i = 0; i < swig_module.size; i++) {
        swig_lua_class *c = (swig_lua_class *)swig_module.types[i]->clientdata;
        if (!c || !c->fqname) continue;
        SWIG_Lua_get_class_metatable(L, c->fqname);
        if (lua_istable(L, -1)) {
            lua_pushcfunction(L, nbs_lua_free);
            lua_setfield(L, -2, "__gc");
            lua_pushcfunction(L, nbs_lua_free);
            lua_setfield(L, -2, "__close");
            if (lua_getfield(L, -1, ".fn") == LUA_TTABLE) {
                lua_pushcfunction(L, nbs_lua_free);
                lua_setfield(L, -2, "close");
                lua_pushcfunction(L, nbs_lua_is_closed);
                lua_setfield(L, -2, "is_closed");
            }
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
}
%}

%init %{
    nbs_lua_install_lifetime(L);
%}
