"""How the library finds its Python: baked interpreter, PYMOORFEM_PYTHON, or the enclosing venv."""
import os
import subprocess
import sys

from capi_helpers import EXAMPLES, FAKE_INPUT, fake_env, run, tagged


def test_baked_interpreter_is_the_building_one(capi, hosts, fake_input):
    proc = run([hosts["md_host"], fake_input, 0.1, 0.1], fake_env(PYMOORFEM_CAPI_BACKEND="prefix_backend"))
    assert tagged(proc.stderr, "PREFIX")[0][0] == sys.prefix


def test_relocated_library_finds_the_enclosing_venv(tmp_path):
    """Nothing baked in, no environment variable: the .so walks up to the venv's pyvenv.cfg."""
    from pymoorfem.abi.capi_build import build_capi

    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", "--system-site-packages", str(venv)],
                   check=True)
    # the new venv sees the base interpreter's packages; let it also see this environment's (numba,
    # scipy, … may live only here), as a venv layered on this one would
    import sysconfig
    site = venv / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}" / "site-packages"
    paths = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "_pymoorfem_test_parent_env.pth").write_text("\n".join(sorted(paths)) + "\n")
    lib = build_capi(venv / "lib" / "moordyn-capi", python="")
    include = lib.parent.parent / "include"
    exe = tmp_path / "md_host"
    subprocess.run([*os.environ.get("CC", "cc").split(), "-std=c99", f"-I{include}",
                    str(EXAMPLES / "md_host.c"), "-o", str(exe),
                    f"-L{lib.parent}", "-lmoordyn", f"-Wl,-rpath,{lib.parent}", "-lm"], check=True)
    inp = tmp_path / "fake.txt"
    inp.write_text(FAKE_INPUT)
    proc = run([exe, inp, 0.1, 0.1], fake_env(PYMOORFEM_CAPI_BACKEND="prefix_backend"))
    assert tagged(proc.stderr, "PREFIX")[0][0] == str(venv)


def test_explicit_interpreter_variable_wins(capi, hosts, fake_input):
    proc = run([hosts["md_host"], fake_input, 0.1, 0.1],
               fake_env(PYMOORFEM_CAPI_BACKEND="prefix_backend", PYMOORFEM_PYTHON=sys.executable))
    assert tagged(proc.stderr, "EXECUTABLE")[0][0] == sys.executable

