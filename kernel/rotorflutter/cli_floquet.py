"""``rotorflutter floquet``: Floquet stability around the azimuth in forward flight, against the ψ = 90° snapshot.

Kept apart from :mod:`rotorflutter.cli` (which registers it); importing it loads no kernel.
"""
from __future__ import annotations

import math


def add_parser(sub, common, epilog: str) -> None:
    """The ``floquet`` sub-command, with the common options of the other studies."""
    p = sub.add_parser("floquet", epilog=epilog,
                       help="Floquet stability of the blade around the azimuth in forward flight (every root, real "
                            "ones included), against the frozen psi = 90 deg snapshot, per CG")
    common(p, cg_many=True)
    p.add_argument("--speeds", type=float, nargs="+", metavar="KT", default=None,
                   help="forward speeds, kt (default: --points speeds over --speed-range)")
    p.add_argument("--steps", type=int, default=48, metavar="N",
                   help="azimuth steps per revolution (default 48; raised where the highest mode needs more)")
    p.add_argument("--scheme", choices=("exponential", "rk4"), default="exponential",
                   help="monodromy integration: fourth-order piecewise exponentials (default) or Runge-Kutta")
    p.add_argument("--roots", action="store_true", help="print every reported root at every speed, not only the "
                                                        "first instability")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=1, help="CGs computed at a time in separate local processes")
    g.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="run the CGs on a Dask cluster (tcp://host:8786); the result is the same as a local run")


def _speed(f) -> str:
    return "none" if f is None else f"{f.forward_speed_kt:.1f}"


def _what(f, omega) -> str:
    if f is None:
        return "stable at every speed"
    per_rev = f" at {f.frequency_rad_s / omega:.2f}/rev" if not f.real else ""
    return f"{f.kind} ({f.mode}{per_rev}" + (f", sigma {f.decay_rate_1_s:+.3g} 1/s" if f.from_lowest else "") + ")"


def run(args, out, options: dict, cg_kwargs: dict, json_text) -> int:
    """Compute and print the Floquet study (a table, ``--json``, ``--csv`` PATH of every reported root)."""
    from .bladefile import load_blade
    from .cli_guards import emit_csv
    from .studies.distributed import ClusterError
    from .studies.floquet_sweep import floquet_cg_study

    if options.pop("method", None) not in (None, "p"):
        raise ValueError("--method does not apply to floquet: it integrates the state space (every root)")
    if options.pop("matched", False):
        raise ValueError("--matched does not apply to floquet (it is a k-method option)")
    if args.steps < 4 or args.steps > 4096:
        raise ValueError(f"--steps must be 4-4096, got {args.steps}")
    if args.speeds is not None and (len(args.speeds) > 2000 or not all(math.isfinite(v) and v >= 0 for v in args.speeds)):
        raise ValueError("--speeds: expected at most 2000 forward speeds >= 0 kt")
    blade = load_blade(args.blade)
    try:
        res = floquet_cg_study(blade, speeds=args.speeds, steps=args.steps, scheme=args.scheme,
                               first_only=not (args.roots or args.csv or args.json), workers=args.workers,
                               scheduler=args.scheduler, progress=not args.json, **cg_kwargs, **options)
    except ClusterError as exc:
        raise OSError(str(exc)) from exc
    if args.csv:
        text = "".join(s.to_csv() if i == 0 else s.to_csv().split("\n", 1)[1] for i, s in enumerate(res))
        if emit_csv(args, text, out):
            return 0
    if args.json:
        out.write(json_text([s.to_dict() for s in res]) + "\n")
        return 0
    s0 = res[0]
    out.write(f"{blade.name}: {s0.model} model, {s0.modes} modes, {s0.elements} strips, {s0.steps} azimuth steps per "
              "revolution; first instability (any root with sigma > 0) around the azimuth (Floquet) and frozen at "
              "psi = 90 deg (snapshot), forward speed kt\n")
    out.write(f"  {'CG %c':>6} {'Floquet kt':>11} {'mu':>6}  {'Floquet':<40} {'snapshot kt':>11}  snapshot\n")
    for s in res:
        f, n = s.first, s.snapshot
        mu = "" if f is None else f"{f.advance_ratio:.3f}"
        out.write(f"  {s.cg_chord_percent:6.1f} {_speed(f):>11} {mu:>6}  {_what(f, s.rotor_speed_rad_s):<40} {_speed(n):>11}  {_what(n, s.rotor_speed_rad_s)}\n")
        if args.roots:
            for r in s.rows():
                out.write(f"      {r['forward_speed_kt']:7.1f} kt  sigma {r['sigma_1_s']:+10.4f} 1/s  "
                          f"{r['frequency_per_rev']:7.3f}/rev  {r['kind']:<11} {r['mode']:<4} harmonic {r['harmonic']:+d}"
                          f" ({100 * r['harmonic_share']:.0f}%)\n")
    out.write("  left out: radial flow, the trim state (coning, cyclic pitch, steady deflections) and the apparent-mass "
              "terms in dU/dt; reversed flow as the airfoil seen from its trailing edge\n")
    return 0
