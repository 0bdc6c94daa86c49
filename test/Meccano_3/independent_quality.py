#!/usr/bin/env python3
# Copyright (c) 2026 The Meccano_3 authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Recomputes the quality figures of a TetGen mesh (.node/.ele) with numpy, independently of the C++
toolkit, and compares them with the JSON that measure_mesh printed for the same mesh.

usage: independent_quality.py BASE MEASURE_JSON     (BASE.node and BASE.ele)
"""
import json
import sys

import numpy as np


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split('#')[0].split()
            if line:
                rows.append(line)
    return rows


def main():
    base, measured_path = sys.argv[1], sys.argv[2]
    node = read_table(base + '.node')
    ele = read_table(base + '.ele')
    first = int(node[1][0])
    points = np.array([[float(x) for x in r[1:4]] for r in node[1:]])
    tets = np.array([[int(x) - first for x in r[1:5]] for r in ele[1:]])
    p = points[tets]                                  # (T, 4, 3)

    # Mean ratio from the Jacobian against the equilateral reference, the paper's form:
    # q = 3 sigma^(2/3) / |A W^-1|_F^2 with sigma = det(A W^-1).
    w_inv = np.array([[1, -1 / np.sqrt(3), -1 / np.sqrt(6)],
                      [0, 2 / np.sqrt(3), -1 / np.sqrt(6)],
                      [0, 0, np.sqrt(1.5)]])
    a = np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]], axis=2)  # columns
    s = a @ w_inv
    sigma = np.linalg.det(s)
    frob = np.einsum('tij,tij->t', s, s)
    q = np.sign(sigma) * 3 * np.abs(sigma) ** (2 / 3) / frob

    # Dihedral angles from the two face directions orthogonal to each edge.
    angles = []
    for i, j in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]:
        k, l = [v for v in range(4) if v not in (i, j)]
        e = p[:, j] - p[:, i]
        e /= np.linalg.norm(e, axis=1)[:, None]
        u = p[:, k] - p[:, i]
        v = p[:, l] - p[:, i]
        u -= np.einsum('ti,ti->t', u, e)[:, None] * e
        v -= np.einsum('ti,ti->t', v, e)[:, None] * e
        c = np.einsum('ti,ti->t', u, v) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        angles.append(np.degrees(np.arccos(np.clip(c, -1, 1))))
    angles = np.concatenate(angles)

    mine = {
        'tetrahedra': len(tets),
        'vertices': len(points),
        'inverted': int((sigma < 0).sum()),
        'min_mean_ratio': float(q.min()),
        'mean_mean_ratio': float(q.mean()),
        'below_0_1': int((q < 0.1).sum()),
        'below_0_2': int((q < 0.2).sum()),
        'below_0_3': int((q < 0.3).sum()),
        'histogram_0_05': np.histogram(q[q > 0], bins=20, range=(0, 1))[0].tolist(),
        'min_dihedral_angle_deg': float(angles.min()),
        'max_dihedral_angle_deg': float(angles.max()),
    }
    theirs = json.load(open(measured_path))['quality']
    failures = []
    for key, value in mine.items():
        other = theirs[key]
        if isinstance(value, float):
            ok = abs(value - other) <= 1e-9 * max(1.0, abs(value))
        else:
            ok = value == other
        print(f'{key:24} numpy {value}   toolkit {other}   {"ok" if ok else "MISMATCH"}')
        if not ok:
            failures.append(key)
    if failures:
        print('mismatch:', ', '.join(failures))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
