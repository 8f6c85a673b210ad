#!/usr/bin/python3
"""Writes tests/data/wahba_ahrs.csv: Davenport's q-method and QUEST quaternions from the ahrs
package (PyPI ahrs 0.4.0, an implementation independent of this project: ahrs.filters.Davenport
and ahrs.filters.QUEST) on random pairs of noisy vector observations.

Run:  python3 -m venv build/ahrs-venv && build/ahrs-venv/bin/pip install ahrs==0.4.0
      build/ahrs-venv/bin/python tests/data/gen_wahba_ahrs.py tests/data
(tests/data/PROVENANCE.md.)

ahrs fixes the reference directions: gravity g_q = (0, 0, g) (g = 1 here) and the field
m_q = (cos dip, 0, sin dip). Each row: weights w_acc, w_mag uniform in [0.1, 1]; dip uniform in
[-80, 80] deg; a uniformly random attitude; the body vectors acc, mag = the true attitude applied
to g_q, m_q, plus Gaussian noise of 0.02 per component, normalised (ahrs's QUEST normalises;
Davenport is given the same unit vectors). ahrs returns (q0, q1, q2, q3) with K[0, 0] = sigma:
Shuster's quaternion in scalar-first order, so its A(q) maps the references to the body.
Columns: w_acc,w_mag,dip_deg,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,dav_q0..dav_q3,quest_q0..quest_q3
(Python's repr, which round-trips the double).
"""

import os
import sys

import numpy as np
from ahrs.filters import QUEST, Davenport


def random_rotation(rng):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def main(out_dir):
    rng = np.random.default_rng(20261224)
    rows = []
    for _ in range(200):
        w = rng.uniform(0.1, 1.0, size=2)
        dip = rng.uniform(-80.0, 80.0)
        g_q = np.array([0.0, 0.0, 1.0])
        m_q = np.array([np.cos(np.radians(dip)), 0.0, np.sin(np.radians(dip))])
        A = random_rotation(rng)
        acc = A @ g_q + rng.normal(scale=0.02, size=3)
        mag = A @ m_q + rng.normal(scale=0.02, size=3)
        acc /= np.linalg.norm(acc)
        mag /= np.linalg.norm(mag)
        dav = Davenport(weights=w, magnetic_dip=dip, gravity=1.0)
        assert np.allclose(dav.g_q, g_q) and np.allclose(dav.m_q, m_q)
        q_dav = dav.estimate(acc=acc, mag=mag)
        q_quest = QUEST(weights=w, magnetic_dip=dip).estimate(acc=acc, mag=mag)
        rows.append([*w, dip, *acc, *mag, *np.real(q_dav), *q_quest])
    with open(os.path.join(out_dir, "wahba_ahrs.csv"), "w") as f:
        f.write("w_acc,w_mag,dip_deg,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,"
                "dav_q0,dav_q1,dav_q2,dav_q3,quest_q0,quest_q1,quest_q2,quest_q3\n")
        for r in rows:
            f.write(",".join(repr(float(v)) for v in r) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(__file__))
