"""The run-level scripts read run folders through the package, which they find by themselves."""
import os
import subprocess

from conftest import ROOT


def script(name, *args):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SHOCKFRAC_PYTHONPATH")}
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    done = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", name), *args], env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_print_summary(coupled_run):
    text = script("print_summary.py", os.path.join(coupled_run, "summary.json"))
    assert text.startswith("case validation-coarse (axisymmetric): completed, t = 2 us")
    assert script("print_summary.py", coupled_run) == text


def test_plot_damage(coupled_run, tmp_path):
    png = tmp_path / "damage.png"
    script("plot_damage.py", coupled_run, str(png))
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    last = os.path.join(coupled_run, "fields", "solid_0002.vtu")
    script("plot_damage.py", last, str(tmp_path / "last.png"))
    assert (tmp_path / "last.png").stat().st_size > 10000


def test_plot_damage_3d(tmp_path):
    """The 3D pictures of D from a solid-only 3D slice (cases/solid_pulse_slice.yaml)."""
    from conftest import shockfrac
    out = tmp_path / "slice"
    shockfrac("run", os.path.join(ROOT, "cases", "solid_pulse_slice.yaml"), "--out", str(out),
              "--quiet", "--set", "geometry=3d", "--set", "solid.h=0.5 mm", "--set", "time.end=1 us",
              "--set", "output.every=1 us")
    png = tmp_path / "damage3d.png"
    script("plot_damage_3d.py", str(out), str(png), "slice")
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 10000
