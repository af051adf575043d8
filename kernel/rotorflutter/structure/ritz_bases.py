r"""Ritz bases for flap, lag and torsion of the uniform beam, and its bending stiffness turned by the pitch.

The functions of :mod:`rotorflutter.structure.shapes` at given points, as the columns the Ritz matrices of
:mod:`rotorflutter.studies.elastic_flap_lag` are integrated from; lengths are fractions of the beam length. The
turned stiffness is that of a section whose principal axes are rotated by the pitch Θ: the flatwise and edgewise
curvatures are w″cos Θ + v″sin Θ and w″sin Θ − v″cos Θ (w up, v against the rotation, Θ nose up).
"""
from __future__ import annotations

import numpy as np

from .shapes import beam_roots, bending_shape, torsion_shape


#: The Ritz bases of :func:`bending_basis`: the root conditions, and 'sprung' — the rigid mode x on the hinge with
#: clamped–free modes, whose root slope is the rigid mode's alone (a root spring acts on it; their root moment is
#: free, as a stiff spring's is).
BASES = ("hinged", "cantilever", "sprung")


def bending_basis(root: str, n: int, x):
    """[shapes, slopes, curvatures], each (len(x), n): n Ritz bending functions at x ∈ [0, 1]: the non-rotating
    modes of the root condition, a hinged root's first being the rigid mode x ('sprung': the rigid mode x and the
    clamped–free modes, see :data:`BASES`)."""
    if root not in BASES:
        raise ValueError(f"bending basis must be one of {BASES}, got {root!r}")
    x = np.asarray(x, float)
    if n == 0:
        return [np.zeros((x.size, 0))] * 3
    rigid = root in ("hinged", "sprung")
    shapes = "cantilever" if root == "sprung" else root
    betas = beam_roots(shapes, n - rigid) if n - rigid > 0 else []
    cols = [[bending_shape(shapes, b, x, derivative=d) for b in betas] for d in (0, 1, 2)]
    if rigid:
        cols[0].insert(0, x.copy())
        cols[1].insert(0, np.ones_like(x))
        cols[2].insert(0, np.zeros_like(x))
    return [np.column_stack(c) if c else np.zeros((x.size, 0)) for c in cols]


def torsion_basis(n: int, x):
    """[shapes, slopes], each (len(x), n): the clamped–free rod's torsion modes sin((k − ½)πx), k = 1 … n."""
    x = np.asarray(x, float)
    return (np.column_stack([torsion_shape(k, x) for k in range(1, n + 1)]) if n else np.zeros((x.size, 0)),
            np.column_stack([torsion_shape(k, x, 1) for k in range(1, n + 1)]) if n else np.zeros((x.size, 0)))


def turned_stiffness(flatwise: float, edgewise: float, theta):
    """K(Θ), K′(Θ), K″(Θ) = dK/dΘ, d²K/dΘ²: the bending stiffness in (w″, v″) of principal stiffnesses
    EI₁ = ``flatwise``, EI₂ = ``edgewise`` turned by the pitch Θ (rad), arrays (…, 2, 2) for each Θ of ``theta``:
    K_ww = EI₁cos²Θ + EI₂sin²Θ, K_vv = EI₁sin²Θ + EI₂cos²Θ, K_wv = (EI₁ − EI₂) sinΘ cosΘ."""
    e1, e2 = flatwise, edgewise
    theta = np.asarray(theta, float)
    c2, s2 = np.cos(2 * theta), np.sin(2 * theta)
    k = np.empty(theta.shape + (2, 2))
    k[..., 0, 0] = 0.5 * (e1 + e2) + 0.5 * (e1 - e2) * c2
    k[..., 1, 1] = 0.5 * (e1 + e2) - 0.5 * (e1 - e2) * c2
    k[..., 0, 1] = k[..., 1, 0] = 0.5 * (e1 - e2) * s2
    d = np.empty_like(k)
    d[..., 0, 0], d[..., 1, 1] = -(e1 - e2) * s2, (e1 - e2) * s2
    d[..., 0, 1] = d[..., 1, 0] = (e1 - e2) * c2
    dd = np.empty_like(k)
    dd[..., 0, 0], dd[..., 1, 1] = -2 * (e1 - e2) * c2, 2 * (e1 - e2) * c2
    dd[..., 0, 1] = dd[..., 1, 0] = -2 * (e1 - e2) * s2
    return k, d, dd
