/* make install PREFIX=... gives headers, both libraries and neatbiped.pc, and a program outside the
 * tree builds with `cc app.c $(pkg-config --cflags --libs neatbiped)` and runs; a host program in a
 * folder of its own (tests/install/host_app.c, copied out), built with pkg-config only against the
 * installed copy, replays a shipped champion to its recorded distance and resumes a run from its
 * checkpoint for one generation exactly as evolve does, with public calls only. */
#include <check.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

START_TEST(test_install_and_pkg_config)
{
    const char *bin = getenv("NB_BIN");
    char build[256], cwd[1024], cmd[4096];
    const char *san;
    FILE *f;
    snprintf(build, sizeof build, "%s", bin ? bin : "build/bin");
    if (strrchr(build, '/')) *strrchr(build, '/') = 0;
    san = strstr(build, "asan") ? "-fsanitize=address,undefined" : "";
    ck_assert_ptr_nonnull(getcwd(cwd, sizeof cwd));
    snprintf(cmd, sizeof cmd, "rm -rf %s/test-install && make --no-print-directory -s install BUILD=%s%s PREFIX=%s/%s/test-install >/dev/null",
             build, build, *san ? " SAN=1" : "", cwd, build);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s/test-install-app.c", build);
    f = fopen(cmd, "w");
    ck_assert_ptr_nonnull(f);
    fputs("#include <neatbiped/neatbiped.h>\n#include <stdio.h>\n#include <string.h>\n"
          "int main(void) { nb_morph m; char msg[128];\n"
          "  if (nb_morph_from_name(\"male-p95\", &m, msg, sizeof msg) != NB_OK) { puts(msg); return 1; }\n"
          "  if (nb_morph_from_name(\"nobody\", &m, msg, sizeof msg) == NB_OK) return 2;\n"
          "  printf(\"%s %.3f\\n\", nb_version(), m.height_m); return 0; }\n", f);
    ck_assert_int_eq(fclose(f), 0);
    snprintf(cmd, sizeof cmd,
             "export PKG_CONFIG_PATH=%s/%s/test-install/lib/pkgconfig; "
             "cc -std=c99 -Wall -Werror %s %s/test-install-app.c $(pkg-config --cflags --libs neatbiped) -o %s/test-install-app && "
             "LD_LIBRARY_PATH=%s/%s/test-install/lib %s/test-install-app > %s/test-install-app.out",
             cwd, build, san, build, build, cwd, build, build, build);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "grep -qx '0.1.0 1.868' %s/test-install-app.out", build);
    ck_assert_int_eq(system(cmd), 0);
    /* outside /usr: the program finds the library without LD_LIBRARY_PATH (the .pc's rpath) */
    snprintf(cmd, sizeof cmd, "env -u LD_LIBRARY_PATH %s/test-install-app > %s/test-install-app.out2 2>&1 && "
             "grep -qx '0.1.0 1.868' %s/test-install-app.out2", build, build, build);
    ck_assert_msg(system(cmd) == 0, "the installed program does not find libneatbiped.so.0 by itself");
    /* --cflags needs neither Bullet's nor cJSON's development files: no public header includes them */
    snprintf(cmd, sizeof cmd, "PKG_CONFIG_PATH=%s/%s/test-install/lib/pkgconfig pkg-config --cflags neatbiped | grep -qi 'bullet\\|cjson'",
             cwd, build);
    ck_assert_msg(system(cmd) != 0, "pkg-config --cflags neatbiped pulls in Bullet's or cJSON's headers");
    /* neatbiped-static.pc links the static library (pkg-config --static still picks the .so) */
    snprintf(cmd, sizeof cmd,
             "export PKG_CONFIG_PATH=%s/%s/test-install/lib/pkgconfig; "
             "cc -std=c99 -Wall -Werror %s %s/test-install-app.c $(pkg-config --cflags --libs neatbiped-static) -o %s/test-install-static && "
             "! readelf -d %s/test-install-static | grep -q 'NEEDED.*libneatbiped' && "
             "env -u LD_LIBRARY_PATH %s/test-install-static | grep -qx '0.1.0 1.868'",
             cwd, build, san, build, build, build, build);
    ck_assert_msg(system(cmd) == 0, "neatbiped-static does not link the static library");
    /* the shared library carries its soname */
    snprintf(cmd, sizeof cmd, "readelf -d %s/test-install/lib/libneatbiped.so | grep -q 'SONAME.*libneatbiped.so.0'", build);
    ck_assert_int_eq(system(cmd), 0);
}
END_TEST

static int sh(const char *fmt, ...)
{
    char cmd[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    return system(cmd);
}

START_TEST(test_host_program_outside_the_tree)
{
    const char *bin = getenv("NB_BIN"), *data = getenv("NB_DATA");
    char build[256], cwd[1024], tmp[] = "/tmp/nb-host-XXXXXX", prefix[1400];
    const char *san;
    snprintf(build, sizeof build, "%s", bin ? bin : "build/bin");
    if (strrchr(build, '/')) *strrchr(build, '/') = 0;
    if (!data) data = "data";
    san = strstr(build, "asan") ? "-fsanitize=address,undefined" : "";
    ck_assert_ptr_nonnull(getcwd(cwd, sizeof cwd));
    ck_assert_ptr_nonnull(mkdtemp(tmp));
    snprintf(prefix, sizeof prefix, "%s/%s/test-install-host", cwd, build);
    ck_assert_int_eq(sh("rm -rf %s && make --no-print-directory -s install BUILD=%s%s PREFIX=%s >/dev/null", prefix, build,
                        *san ? " SAN=1" : "", prefix), 0);
    /* a small run of 2 generations, its checkpoint, and the same run resumed for a third by evolve */
    ck_assert_int_eq(sh("%s/evolve --pop 24 --trial-seconds 2 --harness-gens 3 --seed 7 --gens 2 --threads 1 --quiet --out %s/run",
                        bin ? bin : "build/bin", tmp), 0);
    ck_assert_int_eq(sh("cp %s/run/checkpoint.json %s/gen2.json && cp %s/champions/v6/female-p50.json %s/champion.json && "
                        "cp tests/install/host_app.c %s/", tmp, tmp, data, tmp, tmp), 0);
    ck_assert_int_eq(sh("%s/evolve --resume --gens 3 --threads 1 --quiet --out %s/run && cp %s/run/checkpoint.json %s/gen3.json",
                        bin ? bin : "build/bin", tmp, tmp, tmp), 0);
    /* built in its own folder with pkg-config alone: no -I or -L into this tree */
    ck_assert_int_eq(sh("cd %s && export PKG_CONFIG_PATH=%s/lib/pkgconfig && "
                        "cc -std=c99 -Wall -Werror %s host_app.c $(pkg-config --cflags --libs neatbiped) -o host_app && "
                        "env -u LD_LIBRARY_PATH ./host_app champion.json gen2.json gen3.json > host_app.out 2>&1",
                        tmp, prefix, san), 0);
    ck_assert_int_eq(sh("grep -q '^champion female-p50: replayed to its recorded distance' %s/host_app.out && "
                        "grep -q '^resumed generation 2 -> 3: the population evolve wrote, bit for bit' %s/host_app.out", tmp, tmp), 0);
    /* and it fails when the resumed run differs (the check can fail): gen2 is not gen3 */
    ck_assert_int_ne(sh("cd %s && env -u LD_LIBRARY_PATH ./host_app champion.json gen2.json gen2.json > /dev/null 2>&1", tmp), 0);
    ck_assert_int_eq(sh("rm -rf %s %s", tmp, prefix), 0);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("install");
    TCase *t = tcase_create("install");
    SRunner *r;
    int failed;
    tcase_add_test(t, test_install_and_pkg_config);
    tcase_add_test(t, test_host_program_outside_the_tree);
    tcase_set_timeout(t, 600);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
