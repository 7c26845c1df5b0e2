"""README.md's code blocks work as written: the Python example runs, the two C embedding snippets
compile cleanly (-std=c99 -Wall -Wextra -pedantic -Werror) against the headers and an exported
controller."""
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


def test_c_embedding_snippets_compile(tmp_path):
    cc = os.environ.get("CC", "cc")
    lib_snippet, export_snippet = blocks("c")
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
    assert len(blocks("python")) == 1 and len(blocks("c")) == 2
    if not blocks("sh"):
        pytest.fail("README.md lost its shell blocks")
