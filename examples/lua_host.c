/* lua_host — a C program that embeds Lua 5.4 and lets a script drive the biped's control loop
 * through the neatbiped module (linked in: luaL_requiref, no shared module needed). The script
 * (default examples/lua/host_loop.lua) loads a champion and prints one line per simulated second
 * through the host's own output function.
 *
 *   build/lua/lua_host [--script FILE] [--seconds S] CHAMPION.json
 *
 * Built by bindings/lua/lua.mk (make lua-test runs it), not by the main Makefile: it needs
 * liblua5.4 and the SWIG wrapper. */
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int luaopen_neatbiped(lua_State *L);

/* host_print(text): the host decides where the script's lines go. */
static int host_print(lua_State *L)
{
    printf("[host] %s\n", luaL_checkstring(L, 1));
    fflush(stdout);
    return 0;
}

int main(int argc, char **argv)
{
    const char *script = "examples/lua/host_loop.lua", *champion = NULL;
    double seconds = 10;
    lua_State *L;
    int i, rc = 0;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--script") && i + 1 < argc) script = argv[++i];
        else if (!strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = atof(argv[++i]);
        else if (argv[i][0] != '-' && !champion) champion = argv[i];
        else { fprintf(stderr, "usage: lua_host [--script FILE] [--seconds S] CHAMPION.json\n"); return 2; }
    }
    if (!champion) { fprintf(stderr, "usage: lua_host [--script FILE] [--seconds S] CHAMPION.json\n"); return 2; }
    if (!(L = luaL_newstate())) { fprintf(stderr, "lua_host: out of memory\n"); return 1; }
    luaL_openlibs(L);
    luaL_requiref(L, "neatbiped", luaopen_neatbiped, 0);   /* package.loaded.neatbiped: require finds it */
    lua_pop(L, 1);
    lua_pushstring(L, champion);
    lua_setglobal(L, "CHAMPION");
    lua_pushnumber(L, seconds);
    lua_setglobal(L, "SECONDS");
    lua_pushcfunction(L, host_print);
    lua_setglobal(L, "host_print");
    if (luaL_dofile(L, script) != LUA_OK) {
        /* a library error is a table whose tostring is "NB_ERR_...: message" */
        fprintf(stderr, "lua_host: %s\n", luaL_tolstring(L, -1, NULL));
        rc = 1;
    }
    lua_close(L);   /* every handle's __gc runs here */
    return rc;
}
