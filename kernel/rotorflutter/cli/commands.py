"""Command line: ``rotorflutter modes|sweep|cg-study|overspeed|convergence|map|floquet|flap-lag|typical-section``.

Errors in blade files or options print one line (``error: …``) and exit with status 2; ``--json``
output is strict JSON (a value that is not finite is ``null``). ``--help`` loads no kernel.
A k-method result is printed with the p-k result of the same model beside it wherever
the two differ by more than the tolerance of :func:`rotorflutter.book.report.points_differ`.
"""
from __future__ import annotations

import argparse
import csv
import io
import json
import os
import sys
import warnings

import numpy as np

from . import guards as cli_guards
from ..options import resolve
from .request import options_of, physics_of
from .. import listing
from ..analysis import DEFECT_NAMES, PHYSICS_NAMES, Defects
from ..methods import METHODS, SOLVERS
from ..limits import MAX_BLADE_FILE_BYTES, MAX_ELEMENTS, MAX_MODES_PER_FAMILY, MAX_POINTS, MIN_ELEMENTS, MIN_POINTS

EXIT_USAGE = 2
BOUNDS = (f"Bounds: strip elements {MIN_ELEMENTS}-{MAX_ELEMENTS}; sweep points {MIN_POINTS}-{MAX_POINTS}; modes up to "
          f"{MAX_MODES_PER_FAMILY}+{MAX_MODES_PER_FAMILY}, and no mode family (bending, torsion) larger than the number "
          f"of elements; blade files up to {MAX_BLADE_FILE_BYTES // 1024} KiB. Bad input gives one line 'error: ...' "
          f"and exit status {EXIT_USAGE}.")
_ELEMENTS_HELP = f"strip elements p, {MIN_ELEMENTS}-{MAX_ELEMENTS} (default {listing.ELEMENTS})"
_MODES_BOUND = f"at most {MAX_MODES_PER_FAMILY} per family, and no more than the elements"


def _json_safe(obj):
    """``obj`` with every float that is not finite replaced by None (JSON has no NaN or Infinity)."""
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _json_safe(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj


def json_text(obj) -> str:
    """Strict JSON of a result's dict (or of a result's own JSON text): no NaN or Infinity tokens."""
    if isinstance(obj, str):
        obj = json.loads(obj)  # reads NaN/Infinity tokens as floats, made null below
    return json.dumps(_json_safe(obj), indent=2, allow_nan=False)


def _common(p: argparse.ArgumentParser, cg_many: bool) -> None:
    p.add_argument("blade", help="blade file (YAML with units), e.g. parameters/uh60a.yaml")
    p.add_argument("--fidelity", choices=("corrected", "thesis"), default="corrected",
                   help="thesis: the listing as it is (defects Q1-Q3, fixed I_alpha, sorting); corrected: all fixed")
    p.add_argument("--defect", action="append", default=[], choices=list(DEFECT_NAMES), metavar="NAME",
                   help=f"switch a listing defect on ({', '.join(DEFECT_NAMES)}); repeatable")
    p.add_argument("--fix", action="append", default=[], choices=list(DEFECT_NAMES), metavar="NAME",
                   help="switch a listing defect off; repeatable")
    p.add_argument("--method", choices=METHODS, default=None,
                   help="solver: k (the listing's V-g), pk (p-k, true damping at real speeds), p (p-method); "
                        "default k for the thesis fidelity, pk for the corrected one")
    p.add_argument("--modes", default=None,
                   help="3 (f1,f2,F1), 5 (f1-f3,F1-F2) or NB+NT, e.g. 4+2 (default: 3 for the thesis fidelity, "
                        f"4+4 for the corrected one; {_MODES_BOUND})")
    p.add_argument("--ill-posed", choices=("refuse", "solve"), default="refuse",
                   help="where the structural mass matrix is not positive definite: report it and solve nothing "
                        "(default), or solve anyway as the listing does")
    p.add_argument("--elements", type=int, default=listing.ELEMENTS, help=_ELEMENTS_HELP)
    p.add_argument("--speed-range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   default=(listing.SWEEP_MIN_FT_S, listing.SWEEP_MAX_FT_S),
                   help="assumed forward speeds swept, ft/s (default 1 901)")
    p.add_argument("--points", type=int, default=None,
                   help=f"sweep points, {MIN_POINTS}-{MAX_POINTS} (default 300 for k, 61 for pk and p)")
    p.add_argument("--rotating", choices=("auto", "yntema", "southwell", "ritz"), default="auto",
                   help="bending centrifugal coefficients (default: Yntema where it applies)")
    p.add_argument("--span", choices=("radius", "hinge_to_tip"), default=None,
                   help="beam over 0..R (the listing) or from the hinge to the tip (default: by the model)")
    _physics_options(p)
    p.add_argument("--matched", action="store_true",
                   help="solve each branch at its own frequency so the flow is the assumed one (no V = b*omega/k recovery)")
    nargs = "+" if cg_many else None
    g = p.add_mutually_exclusive_group()
    g.add_argument("--cg", type=float, nargs=nargs, help="CG offset(s), semichords aft of the elastic axis")
    g.add_argument("--cg-percent", type=float, nargs=nargs, help="CG position(s), %% chord from the leading edge")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.add_argument("--csv", metavar="PATH", help="write the sweep data (g, omega, speeds per branch) as CSV; "
                                                "'-' writes it to standard output instead of the table")
    p.add_argument("--force", action="store_true",
                   help="run a request estimated above the work budget (about 15 min) anyway")


def _physics_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", choices=("listing", "full"), default=None,
                   help="listing: the thesis' structure and aerodynamics; full: every physics item on (default: "
                        "listing for the thesis fidelity, full for the corrected one)")
    p.add_argument("--with", dest="with_", action="append", default=[], choices=list(PHYSICS_NAMES), metavar="ITEM",
                   help=f"switch a physics item on ({', '.join(PHYSICS_NAMES)}); repeatable")
    p.add_argument("--without", action="append", default=[], choices=list(PHYSICS_NAMES), metavar="ITEM",
                   help="switch a physics item off; repeatable")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="rotorflutter",
                                     description="Rotor-blade flutter in forward flight (k-method, p-k, p-method).",
                                     epilog=BOUNDS)
    sub = parser.add_subparsers(dest="command", required=True)
    m = sub.add_parser("modes", help="uncoupled modes: eigenvalues, generalised masses, frequencies", epilog=BOUNDS)
    m.add_argument("blade")
    m.add_argument("--modes", default="3+2", help=f"NB+NT or 3/5 (default 3+2; {_MODES_BOUND})")
    m.add_argument("--elements", type=int, default=listing.ELEMENTS, help=_ELEMENTS_HELP)
    m.add_argument("--fidelity", choices=("corrected", "thesis"), default="corrected")
    m.add_argument("--rotating", choices=("auto", "yntema", "southwell", "ritz"), default="auto")
    m.add_argument("--span", choices=("radius", "hinge_to_tip"), default=None)
    _physics_options(m)
    m.add_argument("--cg", type=float, default=None, help="CG offset, semichords aft of the EA (default the blade's own)")
    m.add_argument("--json", action="store_true")
    _common(sub.add_parser("sweep", help="one flutter sweep (k, p-k or p) and its flutter points", epilog=BOUNDS), cg_many=False)
    _common(sub.add_parser("cg-study", help="flutter points at several CG positions", epilog=BOUNDS), cg_many=True)
    _common(sub.add_parser("overspeed", help="forward flight against hover at over-speed, per CG", epilog=BOUNDS), cg_many=True)
    c = sub.add_parser("convergence", help="first instability (flutter or divergence) against mode set and strip elements, until it settles",
                       epilog=BOUNDS)
    _common(c, cg_many=True)
    c.add_argument("--mode-sets", nargs="+", default=None, metavar="NB+NT",
                   help="mode sets in increasing size (default 2+1 3+2 3+3 4+4 5+5 6+6 8+8)")
    c.add_argument("--element-counts", nargs="+", type=int, default=None, metavar="P",
                   help="strip elements tried with the converged mode set (default 50 100 200)")
    c.add_argument("--tolerance", type=float, default=None,
                   help="relative change of the first flutter speed that counts as converged (default 0.005)")
    c.add_argument("--all", action="store_true", help="run every mode set and element count (a full table)")
    from . import floquet as cli_floquet, map as cli_map

    cli_map.add_parser(sub, _common, BOUNDS)
    cli_floquet.add_parser(sub, _common, BOUNDS)
    from . import flap_lag as cli_flap_lag

    cli_flap_lag.add_parser(sub)
    t = sub.add_parser("typical-section", help="2-DOF pitch-plunge flutter (Theodorsen, k-method)")
    t.add_argument("--mu", type=float, required=True, help="mass ratio m/(pi rho b^2)")
    t.add_argument("--a", type=float, required=True, help="elastic axis, semichords aft of mid-chord")
    t.add_argument("--x-alpha", type=float, required=True, help="CG offset, semichords aft of the EA")
    t.add_argument("--r-alpha-sq", type=float, required=True, help="r_alpha^2 = I_alpha/(m b^2) about the EA")
    t.add_argument("--sigma", type=float, required=True, help="omega_h / omega_alpha")
    t.add_argument("--method", choices=METHODS, default="k", help="solver (default k)")
    t.add_argument("--json", action="store_true")
    return parser


def _pk_beside(blade, sweeps, args, out) -> list:
    """p-k first flutter points of the same model beside k-method sweeps; lines where they differ."""
    from ..book.report import describe_point, points_differ
    from ..studies import cg_study

    opts = {**options_of(args), "method": "pk", "matched": False, "points": None}
    conds = {}
    for s in sweeps:
        conds.setdefault(s.condition, []).append(s.cg_offset)
    checks = {}
    for cond, cgs in conds.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            st = cg_study(blade, cg_offset=cgs, **{**opts, "condition": cond})
        for s in st.sweeps:
            checks[(cond, s.cg_offset)] = s.first_flutter()
    lines = []
    for s in sweeps:
        k, pk = s.first_flutter(), checks[(s.condition, s.cg_offset)]
        if points_differ(k, pk):
            lines.append(f"  p-k of the same model [{s.condition}, CG {s.cg_chord_percent:.1f}%]: {describe_point(pk)} "
                         f"(k-method: {describe_point(k)})")
    return lines


def _cg_kwargs(args) -> dict:
    if args.cg is not None:
        return {"cg_offset": args.cg}
    if args.cg_percent is not None:
        return {"cg_chord_percent": args.cg_percent}
    return {}


def _fmt(v, spec=".1f"):
    return "—" if v is None or (isinstance(v, float) and not np.isfinite(v)) else format(v, spec)


def _flutter_table(points, out) -> None:
    if not points:
        out.write("  no instability in the speed range\n")
        return
    out.write(f"  {'mode':>5} {'branch':>7} {'k_tip':>8} {'omega rad/s':>12} {'V_tip ft/s':>11} {'V_fwd ft/s':>11} "
              f"{'V_fwd kt':>9} {'Omega rad/s':>12} {'sigma 1/s':>10} {'by':>3}\n")
    for f in points:
        flag = "  (V_fwd < 0: tip speed below ΩR)" if f.forward_speed_kt < 0 else ""
        if f.kind != "flutter":
            flag += f"  ({f.kind})"
        sigma = f"{f.decay_rate_1_s:+.4g}" if SOLVERS[f.method].at_real_speeds else "—"
        out.write(f"  {f.mode or '—':>5} {f.branch_label or '—':>7} {f.reduced_frequency:8.4f} {f.frequency_rad_s:12.2f} "
                  f"{f.tip_speed_ft_s:11.1f} {f.forward_speed_ft_s:11.1f} {f.forward_speed_kt:9.1f} "
                  f"{f.rotor_speed_rad_s:12.2f} {sigma:>10} {f.method:>3}{flag}\n")


def _first_line(res) -> str:
    """'  first instability: …' of a sweep (any kind, real roots included)."""
    from ..book.report import describe_point
    from ..results import KNOT

    f = res.first_instability()
    lo, hi = float(res.speed_ft_s[0]) * 0.3048 / KNOT, float(res.speed_ft_s[-1]) * 0.3048 / KNOT
    return "  first instability: " + describe_point(f, (lo, hi) if f is None else None) + "\n"


def _cmd_modes(args, out) -> int:
    from ..io.bladefile import load_blade
    from ..studies import natural_frequencies

    b = load_blade(args.blade)
    if args.elements < 2:
        raise ValueError(f"elements must be >= 2, got {args.elements}")
    if b.spanwise is not None:
        from .spanwise import spanwise_modes

        return spanwise_modes(b, args, out, json_text)
    nf = natural_frequencies(b, cg_offset=args.cg, fidelity=args.fidelity, modes=args.modes, elements=args.elements,
                             rotating=args.rotating, span=args.span, model=args.model, physics=physics_of(args))
    lag = None
    if b.lag_stiffness is not None and b.rotor_speed > 0:  # the file's lag stiffness: lag modes in vacuum
        from ..studies.lag_modes import lag_frequencies, labelled

        lag = labelled(lag_frequencies(b, n_elastic=2))
    if args.json:
        d = nf.to_dict()
        if lag is not None:
            d["lag_modes_in_vacuum_per_rev"] = {lab: w for lab, w in lag}  # not in the flutter model
        out.write(json_text(d) + "\n")
        return 0
    out.write(f"{b.name} ({b.root} root), {args.elements} elements, {nf.basis} basis\n")
    out.write(f"{'mode':>5} {'betaL':>10} {'gen. mass':>12} {'':7} {'omega0 rad/s':>13} {'omega rad/s':>12} {'/rev':>6}\n")
    for r in nf.rows:
        out.write(f"{r['mode']:>5} {_fmt(r['eigenvalue'], '10.6f'):>10} {r['generalized_mass']:12.5g} "
                  f"{r['generalized_mass_unit']:7} {r['nonrotating_rad_s']:13.2f} {r['rotating_rad_s']:12.2f} "
                  f"{_fmt(r['per_rev'], '.2f'):>6}\n")
    out.write("  coupled natural frequencies in vacuum: " + ", ".join(
        f"{w:.2f}" + (f" ({w / b.rotor_speed:.2f}/rev)" if b.rotor_speed > 0 else "") + f" [{lab}]"
        for w, lab in zip(nf.coupled_rad_s, nf.coupled_labels)) + " rad/s\n")
    if lag is not None:
        out.write("  lag modes in vacuum (uniform blade, hinge to tip; not in the flutter model): "
                  + ", ".join(f"{w:.2f}/rev [{lab}]" for lab, w in lag) + "\n")
    return 0


def _study_csv_text(sweeps) -> str:
    fh = io.StringIO(newline="")
    w = csv.writer(fh)
    first = True
    for s in sweeps:
        rows = list(csv.reader(s.csv_text().splitlines()))
        if first:
            w.writerow(["condition", "cg_offset", "cg_chord_percent"] + rows[0])
            first = False
        for r in rows[1:]:
            w.writerow([s.condition, f"{s.cg_offset:.10g}", f"{s.cg_chord_percent:.10g}"] + r)
    return fh.getvalue()


def _cmd_sweep(args, out) -> int:
    from ..io.bladefile import load_blade
    from ..studies import sweep

    blade = load_blade(args.blade)
    res = sweep(blade, **_cg_kwargs(args), **options_of(args))
    beside = _pk_beside(blade, [res], args, out) if SOLVERS[res.method].checked_by else []
    if args.csv and cli_guards.emit_csv(args, res.csv_text(), out):
        return 0
    if args.json:
        d = res.summary()
        if SOLVERS[res.method].checked_by:
            d["pk_differs"] = bool(beside)
        out.write(json_text(d) + "\n")
        return 0
    out.write(f"{res.blade}: {res.fidelity} fidelity, {_METHOD_NAMES[res.method]} (defects on: "
              f"{', '.join(Defects(**res.defects).active()) or 'none'}), CG {res.cg_chord_percent:.1f}% chord "
              f"(x_alpha = {res.cg_offset:g}), modes {res.mode_set}\n")
    out.write("  uncoupled: " + ", ".join(f"{l} {w:.2f}" for l, w in zip(res.mode_labels, res.uncoupled_frequency_rad_s)) + " rad/s\n")
    out.write(_first_line(res))
    _flutter_table(res.flutter, out)
    for line in beside:
        out.write(line + "\n")
    for n in res.notes:
        out.write(f"  note: {n}\n")
    return 0


_METHOD_NAMES = {key: s.label for key, s in SOLVERS.items()}


def _cmd_study(args, out, overspeed: bool) -> int:
    from ..io.bladefile import load_blade
    from ..studies import cg_study, overspeed_comparison

    blade = load_blade(args.blade)
    kw = _cg_kwargs(args)
    if not kw:
        kw = {"cg_chord_percent": list(np.arange(25.0, 91.0, 5.0))}
    asked = options_of(args)
    opts = resolve(asked)  # once: the method, its check and what an ill-posed model does
    check = SOLVERS[opts.method].checked_by
    if overspeed:
        res = overspeed_comparison(blade, progress=not args.json, **kw, **asked)
        studies = [res.forward, res.overspeed]
    else:
        res = cg_study(blade, progress=not args.json, **kw, **asked)
        studies = [res]
    sweeps = [s for st in studies for s in st.sweeps]
    beside = _pk_beside(blade, sweeps, args, out) if check else []
    if args.csv and cli_guards.emit_csv(args, _study_csv_text(sweeps), out):
        return 0
    if args.json:
        d = res.to_dict()
        if check:
            d["pk_differs"] = [line.strip() for line in beside]
        out.write(json_text(d) + "\n")
        return 0
    out.write(f"{blade.name}: {args.fidelity} fidelity, {_METHOD_NAMES[opts.method]}, modes "
              f"{sweeps[0].mode_set}, first instability per CG (flutter or divergence, real roots included)\n")
    for st in studies:
        if overspeed:
            out.write(f"[{st.sweeps[0].condition}]\n")
        out.write(f"  {'CG %c':>6} {'x_alpha':>8} {'mode':>5} {'k_tip':>8} {'omega rad/s':>12} {'V_tip ft/s':>11} "
                  f"{'V_fwd kt':>9} {'sigma 1/s':>10} {'by':>3}  kind\n")
        for r, s in zip(st.table_rows(), st.sweeps):
            flag = "  ill-posed (not solved)" if s.ill_posed and not s.flutter and opts.ill_posed == "refuse" else ""
            sigma = f"{r['decay_rate_1_s']:+.4g}" if r["method"] and SOLVERS[r["method"]].at_real_speeds else "—"
            kind = f"  {r['kind']}" if r["kind"] else ""
            out.write(f"  {r['cg_chord_percent']:6.1f} {r['cg_offset']:8.3f} {r['mode'] or '—':>5} {_fmt(r['reduced_frequency'], '.4f'):>8} "
                      f"{_fmt(r['frequency_rad_s'], '.2f'):>12} {_fmt(r['tip_speed_ft_s']):>11} {_fmt(r['forward_speed_kt']):>9} "
                      f"{sigma:>10} {r['method'] or '—':>3}{kind}{flag}\n")
    for line in beside:
        out.write(line + "\n")
    if any(s.notes for s in sweeps):
        out.write("  (every CG's notes: --json)\n")
    return 0


def _cmd_convergence(args, out) -> int:
    from ..io.bladefile import load_blade
    from ..studies import convergence_study
    from ..studies.convergence import ELEMENTS, MODE_SETS, TOLERANCE

    from ..analysis import parse_modes
    from ..options import check_count, check_modes

    blade = load_blade(args.blade)
    for m in args.mode_sets or ():  # up front, not after the first runs
        check_modes(*parse_modes(m), check_count("elements", args.elements, MIN_ELEMENTS, MAX_ELEMENTS))
    for e in args.element_counts or ():
        check_count("element count", e, MIN_ELEMENTS, MAX_ELEMENTS)
    opts = options_of(args)
    opts.pop("modes")
    kw = dict(mode_sets=args.mode_sets or MODE_SETS, element_counts=args.element_counts or ELEMENTS,
              tolerance=TOLERANCE if args.tolerance is None else args.tolerance, run_all=args.all)
    res = convergence_study(blade, **_cg_kwargs(args), **kw, **opts)
    if args.csv and cli_guards.emit_csv(args, res.csv_text(), out):
        return 0
    if args.json:
        out.write(json_text(res.to_json()) + "\n")
        return 0
    out.write(f"{blade.name}: {res.fidelity} fidelity, {_METHOD_NAMES[res.method]}, convergence of the first "
              f"instability (its speed, or its σ where it is unstable at the lowest speed; tolerance {res.tolerance:g})\n")
    out.write(f"  {'CG %c':>6} {'stage':>8} {'modes':>6} {'elements':>8} {'V_fwd kt':>9} {'omega rad/s':>12} {'mode':>5} "
              f"{'sigma 1/s':>10} {'change':>9}  kind\n")
    for r in res.rows:
        v = "ill-posed" if r.ill_posed and r.forward_speed_kt is None else _fmt(r.forward_speed_kt)
        sigma = ("—" if r.decay_rate_1_s is None or not SOLVERS[r.method].at_real_speeds
                 else f"{r.decay_rate_1_s:+.4g}")
        out.write(f"  {r.cg_chord_percent:6.1f} {r.stage:>8} {r.modes:>6} {r.elements:8d} {v:>9} "
                  f"{_fmt(r.frequency_rad_s, '.2f'):>12} {r.mode or '—':>5} {sigma:>10} {_fmt(r.relative_change, '.2e'):>9}"
                  f"  {r.kind or '—'}\n")
    for cg in res.converged_modes:
        m, e = res.converged_modes[cg], res.converged_elements[cg]
        out.write(f"  CG {cg:.1f}%: converged with modes {m or '— (not reached)'}"
                  + (f" and {e} elements\n" if e else "\n"))
    for n in res.notes:
        out.write(f"  note: {n}\n")
    return 0


def _cmd_typical(args, out) -> int:
    from ..studies.typical_section import typical_section_flutter

    for name in ("mu", "a", "x_alpha", "r_alpha_sq", "sigma"):
        v = getattr(args, name)
        if not np.isfinite(v):
            raise ValueError(f"--{name.replace('_', '-')} must be a finite number, got {v}")
    for name in ("mu", "r_alpha_sq", "sigma"):
        if getattr(args, name) <= 0:
            raise ValueError(f"--{name.replace('_', '-')} must be positive, got {getattr(args, name)}")
    res = typical_section_flutter(args.mu, args.a, args.x_alpha, args.r_alpha_sq, args.sigma, method=args.method)
    if args.json:
        out.write(json_text(res.to_json()) + "\n")
        return 0
    if res.flutter_speed is None:
        out.write("no flutter in the reduced-frequency range searched\n")
    else:
        out.write(f"flutter speed U/(b omega_alpha) = {res.flutter_speed:.4f}, omega/omega_alpha = {res.frequency_ratio:.4f}, "
                  f"k = {res.reduced_frequency:.4f}\n")
    return 0


def _one_line(exc) -> str:
    from ..errors import printable

    text = printable(" ".join(str(exc).split()) or exc.__class__.__name__)
    return text if len(text) <= 600 else text[:597] + "..."


#: Exit status after Ctrl-C (SIGINT), as shells report it (128 + 2).
EXIT_INTERRUPTED = 130


def main(argv=None) -> int:
    """Run the command line; Ctrl-C, SIGTERM and SIGHUP end it with one line and exit status 128 + the signal's number
    (130, 143, 129; no traceback, no process left behind: :mod:`rotorflutter.interrupts`)."""
    from .. import interrupts

    interrupts.install()
    try:
        interrupts.check()
        return _main(argv)
    except BaseException as exc:
        signum = interrupts.signal_of(exc)  # a KeyboardInterrupt in the chain, or a signal received meanwhile
        if signum is None:
            raise
        try:
            sys.stdout.flush()
        except (OSError, ValueError):
            pass
        tty = getattr(sys.stderr, "isatty", lambda: False)()
        print(("\n" if tty else "") + f"error: {interrupts.message(signum)}; no output file was written",
              file=sys.stderr)
        return 128 + int(signum)


def _main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    out = sys.stdout
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            cli_guards.check_csv(args)
            if args.command == "floquet":
                from . import floquet as cli_floquet

                cli_guards.check_cost(args, own_bounds=cli_floquet.check)
            else:
                cli_guards.check_cost(args)
            if args.command == "modes":
                rc = _cmd_modes(args, out)
            elif args.command == "sweep":
                rc = _cmd_sweep(args, out)
            elif args.command == "cg-study":
                rc = _cmd_study(args, out, overspeed=False)
            elif args.command == "overspeed":
                rc = _cmd_study(args, out, overspeed=True)
            elif args.command == "convergence":
                rc = _cmd_convergence(args, out)
            elif args.command == "map":
                from . import map as cli_map

                rc = cli_map.run(args, out, options_of(args), _cg_kwargs(args), json_text)
            elif args.command == "floquet":
                from . import floquet as cli_floquet

                rc = cli_floquet.run(args, out, options_of(args), _cg_kwargs(args), json_text)
            elif args.command == "flap-lag":
                from . import flap_lag as cli_flap_lag

                rc = cli_flap_lag.run(args, out, json_text)
            else:
                rc = _cmd_typical(args, out)
        except BrokenPipeError:  # the reader went away (`rotorflutter sweep … | head`): stop quietly, as Unix tools do
            try:  # Python's flush of stdout at exit would raise again
                os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            except (AttributeError, OSError, ValueError):  # a stdout without a file descriptor (in-process callers)
                pass
            return 0
        except (ValueError, OSError) as exc:  # BladeFileError is a ValueError
            print(f"error: {_one_line(exc)}", file=sys.stderr)
            return EXIT_USAGE
        except MemoryError:
            print("error: out of memory; use fewer strip elements, sweep points or modes", file=sys.stderr)
            return EXIT_USAGE
    seen = set()
    from ..errors import printable

    for w in caught:
        msg = printable(" ".join(str(w.message).split()))
        if msg not in seen and not issubclass(w.category, DeprecationWarning):
            seen.add(msg)
            print(f"warning: {msg}", file=sys.stderr)
    return rc
