"""README.md's code blocks work as written: the Python example runs, the C evolve loop builds and runs
against the library, and the two C embedding snippets compile cleanly (-std=c99 -Wall -Wextra
-pedantic -Werror) against the headers and an exported controller."""
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT, program


def blocks(lang):
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    return re.findall(r"```%s\n(.*?)```" % lang, text, re.S)


def test_python_example_runs():
    (code,) = blocks("python")
    # shorter trials than written (the same calls): 5 s -> 0.5 s
    code = code.replace("tcfg.duration_s = 5", "tcfg.duration_s = 0.5")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    assert out.startswith("3.82"), out


CFLAGS = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-c", "-o", os.devnull]


def test_c_evolve_loop_runs(tmp_path):
    """The evolve loop, as written but shorter (2 generations of 8, 0.5 s trials), linked with the
    static library the way a user links it, runs and prints one line per generation."""
    cc = os.environ.get("CC", "cc")
    code = blocks("c")[0]
    assert "nb_pop_advance" in code and "int main(void)" in code
    code = code.replace("gens = 10", "gens = 2").replace("cfg.pop_size = 64", "cfg.pop_size = 8")
    code = code.replace("tc.duration_s = 5", "tc.duration_s = 0.5")
    src, exe = tmp_path / "evolve.c", tmp_path / "evolve"
    src.write_text(code)
    build = os.environ.get("NB_BUILD", os.path.join(ROOT, "build"))
    libs = subprocess.run(["pkg-config", "--libs", "bullet-float64", "libcjson"], check=True, capture_output=True,
                          text=True).stdout.split()
    subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-I" + os.path.join(ROOT, "include"),
                    str(src), "-o", str(exe), os.path.join(build, "lib", "libneatbiped.a")] + libs +
                   ["-lstdc++", "-lm", "-pthread"] + (["-fsanitize=address,undefined"] if "asan" in build else []),
                   check=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.splitlines()
    assert len(out) == 2 and out[0].startswith("generation 0: harness 1.00, best ") and out[1].startswith("generation 1:")


def test_c_embedding_snippets_compile(tmp_path):
    cc = os.environ.get("CC", "cc")
    _, lib_snippet, export_snippet = blocks("c")
    src = tmp_path / "robot.c"
    src.write_text(lib_snippet)
    subprocess.run([cc] + CFLAGS + ["-I" + os.path.join(ROOT, "include"), str(src)], check=True)
    # the exported controller's snippet: nbexport as the README says, the host's own I/O declared
    subprocess.run([program("nbexport"), os.path.join(ROOT, "data", "champions", "v6", "male-p50.json"), "-o",
                    str(tmp_path / "controller.c")], check=True, capture_output=True)
    host = tmp_path / "main.c"
    host.write_text("#include \"controller.h\"\nvoid read_sensors(nbc_sensors *s);\n"
                    "void write_targets(const nbc_real *t);\nvoid control_tick(void);\n" + export_snippet)
    subprocess.run([cc] + CFLAGS + ["-I" + str(tmp_path), str(host)], check=True)
    subprocess.run([cc] + CFLAGS + [str(tmp_path / "controller.c")], check=True)


def test_snippets_found():
    assert len(blocks("python")) == 1 and len(blocks("c")) == 3
    if not blocks("sh"):
        pytest.fail("README.md lost its shell blocks")
