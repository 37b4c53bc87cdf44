"""A 3D plate entry through the scene builder: runs, keeps the fluid out of the plate,
the disc sensors read, and the peak travels along the plate."""
import numpy as np

from conftest import ROOT  # noqa: F401
from riemannsph import probes
from riemannsph.scenes import PlateScene


def test_plate_3d(tmp_path):
    sc = PlateScene(dim=3, L=0.3, span=0.16, alpha=10.0, U=6.0, c0=120.0, dx=0.02, width=0.8,
                    depth=0.3, length=0.48, probes=[0.08, 0.15, 0.22], probes_w=[0.0, 0.0, 0.04],
                    sensor=0.03, out=str(tmp_path))
    r = sc.run()
    assert r["finite"] and r["inside"] == 0
    t, P = probes.read_probes(tmp_path / "probes.dat")
    assert P.shape[1] == 6                      # 3 point values + 3 disc averages
    tp, pk = probes.peak_times(t, P[:, :3])
    assert np.all(pk > 0.5 * 1000 * 6.0 ** 2)   # every probe got wet and loaded
    assert tp[0] < tp[1]                        # the peak travels from the low edge up the plate
