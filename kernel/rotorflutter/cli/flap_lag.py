"""``rotorflutter flap-lag``: the blade file's elastic flap–lag–torsion blade in hover (the chapter "Flap, lag and
torsion"): its roots at one collective pitch, labelled, and its first instability up to a highest collective, with
and without its lag degrees of freedom.

Kept apart from :mod:`rotorflutter.cli` (which registers it); importing it loads no kernel.
"""
from __future__ import annotations

import math

#: The most Ritz functions per part (flap, lag, torsion) the command accepts.
MAX_FUNCTIONS = 12
#: The highest collective pitch accepted, deg (the blade file's bound on collective_pitch).
MAX_COLLECTIVE_DEG = 34.0


def add_parser(sub) -> None:
    p = sub.add_parser("flap-lag", help="elastic flap-lag-torsion blade in hover: roots at a collective, first "
                       "instability with and without lag (needs the file's lag_stiffness)")
    p.add_argument("blade", help="blade file (YAML with units), e.g. parameters/uh60a.yaml")
    p.add_argument("--collective", type=float, default=None, metavar="DEG",
                   help="collective pitch of the roots, deg (default: the file's collective_pitch, else 8)")
    p.add_argument("--theta-max", type=float, default=20.0, metavar="DEG",
                   help="highest collective of the first-instability search, deg (default 20)")
    p.add_argument("--functions", default="5+5+3", metavar="NF+NL+NT",
                   help=f"Ritz functions in flap, lag and torsion (default 5+5+3; at most {MAX_FUNCTIONS} each)")
    p.add_argument("--advance-ratio", type=float, default=None, metavar="MU",
                   help="also the forward-flight Floquet exponents at this advance ratio, 0-0.5 (with and without lag)")
    p.add_argument("--json", action="store_true")


def _functions(text: str) -> tuple[int, int, int]:
    try:
        n = tuple(int(x) for x in str(text).split("+"))
    except ValueError:
        n = ()
    if len(n) != 3 or not (1 <= n[0] <= MAX_FUNCTIONS and 1 <= n[1] <= MAX_FUNCTIONS and 0 <= n[2] <= MAX_FUNCTIONS):
        raise ValueError(f"--functions: expected NF+NL+NT with 1-{MAX_FUNCTIONS} flap and lag and 0-{MAX_FUNCTIONS} "
                         f"torsion functions, e.g. 5+5+3, got {text!r}")
    return n


def _degrees(name: str, value: float, low: float) -> float:
    if not (math.isfinite(value) and low <= value <= MAX_COLLECTIVE_DEG):
        raise ValueError(f"{name}: expected {low:g} to {MAX_COLLECTIVE_DEG:g} deg, got {value!r}")
    return math.radians(value)


def _critical_dict(c):
    if c is None:
        return None
    if c["theta"] is None:
        return {"collective_deg": None, "trim_limit_deg": math.degrees(c["limit"])}
    return {"collective_deg": math.degrees(c["theta"]), "label": c["label"], "part": c["part"],
            "root_per_rev": {"real": c["root"].real, "imag": c["root"].imag},
            "energy_shares": dict(zip(("flap", "lag", "torsion"), (float(x) for x in c["shares"])))}


def run(args, out, json_text) -> int:
    import numpy as np

    from ..io.bladefile import load_blade
    from ..blade import uniform_idealisation
    from ..book.report.flap_lag_torsion_findings import critical_cell
    from ..studies import elastic_flap_lag as el
    from ..studies import flap_lag_torsion as flt

    funcs = _functions(args.functions)
    theta_max = _degrees("--theta-max", args.theta_max, 0.5)
    blade = uniform_idealisation(load_blade(args.blade))
    eb = flt.from_blade(blade)
    if args.collective is not None:
        theta = _degrees("--collective", args.collective, -20.0)
    else:
        theta = blade.collective_pitch if blade.collective_pitch is not None else math.radians(8.0)
    r = el.roots(eb, theta, funcs)
    labels = flt.labels(r, eb.root == "hinged")
    upper = [i for i in np.argsort(r.roots.imag, kind="stable") if r.roots[i].imag >= -1e-12]
    with_lag = flt.critical_collective(eb, theta_max, funcs)
    no_lag = flt.critical_collective(eb, theta_max, (funcs[0], 0, funcs[2]))
    forward = None
    if args.advance_ratio is not None:
        mu = float(args.advance_ratio)
        if not (math.isfinite(mu) and 0.0 <= mu <= 0.5):
            raise ValueError(f"--advance-ratio: expected 0 to 0.5 (reversed flow is not treated), got {mu!r}")
        from ..studies import elastic_flap_lag_forward as ef

        forward = {"advance_ratio": mu,
                   "largest_real_with_lag_per_rev": float(ef.exponents(eb, theta, mu, funcs).real.max()),
                   "largest_real_without_lag_per_rev": float(ef.exponents(eb, theta, mu, (funcs[0], 0, funcs[2]))
                                                             .real.max())}
    if args.json:
        out.write(json_text({
            "blade": blade.name, "model": "elastic flap-lag-torsion in hover, quasi-steady strips "
            "(rotorflutter.studies.elastic_flap_lag)", "functions": list(funcs),
            "parameters": {"lock": eb.lock, "solidity": eb.solidity, "drag": eb.drag, "root": eb.root,
                           "offset_ratio": eb.offset, "torsion_frequency_per_rev": eb.torsion_frequency,
                           "lag_damper_over_Ib_Omega": eb.lag_damper, "lag_spring_over_Ib_Omega2": eb.root_springs[1]},
            "collective_deg": math.degrees(theta),
            "trim": {"inflow_ratio": r.trim.inflow, "tip_flap_over_L": r.trim.tip_flap, "tip_lag_over_L": r.trim.tip_lag,
                     "tip_twist_rad": r.trim.tip_twist},
            "roots": [{"label": labels[i], "real_per_rev": r.roots[i].real, "frequency_per_rev": r.roots[i].imag,
                       "damping_ratio": -r.roots[i].real / abs(r.roots[i]) if abs(r.roots[i]) > 0 else None,
                       "energy_shares": dict(zip(("flap", "lag", "torsion"), (float(x) for x in r.shares[i])))}
                      for i in upper],
            "first_instability": {"theta_max_deg": math.degrees(theta_max), "with_lag": _critical_dict(with_lag),
                                  "without_lag": _critical_dict(no_lag)},
            "forward_flight": forward}) + "\n")
        return 0
    out.write(f"{blade.name}: elastic flap-lag-torsion blade in hover ({eb.root} root, quasi-steady strips), "
              f"{funcs[0]}+{funcs[1]}+{funcs[2]} Ritz functions; Lock number {eb.lock:.3f}, c_d0 {eb.drag:.4f}, "
              f"torsion {eb.torsion_frequency:.3f}/rev (root clamped)\n")
    out.write(f"trim at collective {math.degrees(theta):.2f} deg: inflow {r.trim.inflow:.4f}, tip flap "
              f"{r.trim.tip_flap:.4f} L, tip lag {r.trim.tip_lag:.4f} L, tip twist {r.trim.tip_twist:+.5f} rad\n")
    out.write(f"  {'root':<10} {'per rev':>9} {'damping':>9}   flap/lag/torsion energy\n")
    for i in upper:
        s = r.roots[i]
        zeta = -s.real / abs(s) if abs(s) > 0 else float("nan")
        out.write(f"  {labels[i]:<10} {s.imag:9.4f} {zeta:9.4f}   "
                  + " / ".join(f"{x:.2f}" for x in r.shares[i]) + "\n")
    out.write(f"first instability up to {math.degrees(theta_max):.1f} deg (any root, real ones too): with lag "
              f"{critical_cell(with_lag, theta_max)}; without lag {critical_cell(no_lag, theta_max)}\n")
    if forward is not None:
        out.write(f"forward flight at mu {forward['advance_ratio']:g}, collective {math.degrees(theta):.2f} deg "
                  f"(Floquet): largest real part {forward['largest_real_with_lag_per_rev']:+.5f}/rev with lag, "
                  f"{forward['largest_real_without_lag_per_rev']:+.5f}/rev without\n")
    return 0
