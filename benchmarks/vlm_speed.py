"""Time the vortex lattice on the King Air (about 1,000 panels) and a sized-up AVL case.

Two geometries: the study's baseline King Air as the aero stage builds it from
config/config.yaml, and tests/data/avl/conv_wing_tail.avl (wing with dihedral, twist and
aileron, horizontal tail with elevator, fin with rudder) with its panel counts raised. The
time is the lattice build (geometry, both influence matrices, LU factorization) plus one
solve (right-hand sides for the 3 freestream components, 3 rotation rates and the 3
controls; forces, all stability and control derivatives, Trefftz plane, strip loads), best
of a few runs on one core; then the same lattice's loads on the whole (alpha, beta) grid of
the large-sideslip tables at once (`Lattice.surface_loads`, its quadratic forms built from the
factored lattice). Last, one whole aero job's physics (`msda.aircraft.aero.analyse`: mass,
three lattices, 16 solves, bodies, drag, stall, the large-sideslip tables, the propellers'
operating points).

    .venv/bin/python benchmarks/vlm_speed.py [--repeat N]
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time
from pathlib import Path

# One core, as the requirement states; set before numpy loads its BLAS.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402  (after the thread limits, set before numpy loads)

from msda.aircraft.aero import analyse, flight_condition  # noqa: E402  (after the thread limits, set before numpy loads)
from msda.aircraft.avlfile import read_avl  # noqa: E402  (after the thread limits, set before numpy loads)
from msda.aircraft.geometry import build, lattice_configuration  # noqa: E402  (after the thread limits, set before numpy loads)
from msda.aircraft.mass import mass_properties  # noqa: E402  (after the thread limits, set before numpy loads)
from msda.aircraft.surfaces import Configuration  # noqa: E402  (after the thread limits, set before numpy loads)
from msda.aircraft.vlm import Lattice  # noqa: E402  (after the thread limits, set before numpy loads)
from msda.config import load  # noqa: E402  (after the thread limits, set before numpy loads)

ROOT = Path(__file__).resolve().parents[1]
GEOMETRY = ROOT / "tests" / "data" / "avl" / "conv_wing_tail.avl"
# (nchord, spanwise vortices per section interval) per surface: 800 + 120 + 72 panels.
PANELS = {"Wing": (10, (24, 16)), "Horizontal tail": (6, 10), "Vertical tail": (6, 12)}


def king_air_sized() -> Configuration:
    """conv_wing_tail with about 1,000 panels."""
    cfg = read_avl(GEOMETRY)
    surfaces = []
    for surface in cfg.surfaces:
        nchord, nspan = PANELS[surface.name]
        if isinstance(nspan, tuple):
            sections = tuple(
                dataclasses.replace(s, nspan=n)
                for s, n in zip(surface.sections, nspan + (None,), strict=True)
            )
            surfaces.append(dataclasses.replace(surface, nchord=nchord, sections=sections))
        else:
            surfaces.append(dataclasses.replace(surface, nchord=nchord, nspan=nspan))
    return dataclasses.replace(cfg, surfaces=tuple(surfaces))


def king_air(config: dict, study) -> Configuration:
    """The baseline King Air's lifting surfaces, moment reference at its CG, at the
    scenario's Mach number (as the aero stage runs them)."""
    geometry = build(config["aircraft"], study.design_point("baseline"))
    cg = tuple(mass_properties(geometry, config["aircraft"]).cg_ft)
    mach = flight_condition(config["scenario"]).mach
    return lattice_configuration(
        geometry, config["lattice"], config["aero"]["section_lift_slope_factor"], cg, mach
    )


def time_lattice(name: str, cfg: Configuration, repeat: int) -> None:
    best_build = best_total = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        lattice = Lattice.from_configuration(cfg)
        built = time.perf_counter()
        result = lattice.solve(4.0, 2.0)
        done = time.perf_counter()
        best_build = min(best_build, built - start)
        best_total = min(best_total, done - start)
    print(
        f"{name}: panels {lattice.n_vortices} ({lattice.n_strips} strips, "
        f"{len(lattice.control_names)} controls)"
    )
    print(
        f"  build + all solves and derivatives: {best_total:.3f} s "
        f"(build {best_build:.3f} s), best of {repeat}"
    )
    print(f"  check: CLtot {result.CLtot:.5f}, CLa {result.CLa:.4f}/rad, Cnb {result.Cnb:.5f}/rad")


def time_grid(cfg: Configuration, alpha_deg, beta_deg, repeat: int) -> None:
    best = float("inf")
    for _ in range(repeat):
        lattice = Lattice.from_configuration(cfg)
        start = time.perf_counter()
        lattice.surface_loads(alpha_deg[:, None], beta_deg[None, :])
        best = min(best, time.perf_counter() - start)
    print(
        f"  loads at {alpha_deg.size} x {beta_deg.size} (alpha, beta): {best * 1e3:.1f} ms "
        f"(after the build), best of {repeat}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs to take the best of")
    args = parser.parse_args()
    config, study = load(ROOT / "config" / "config.yaml")
    time_lattice("King Air baseline", king_air(config, study), args.repeat)
    alpha = np.arange(-6.0, 14.01, 2.0)
    beta = np.concatenate(
        [-np.asarray(config["aero"]["beta_deg"])[:0:-1], config["aero"]["beta_deg"]]
    )
    time_grid(king_air(config, study), alpha, beta, args.repeat)
    time_lattice("conv_wing_tail, sized up", king_air_sized(), args.repeat)
    best = float("inf")
    for _ in range(args.repeat):
        start = time.perf_counter()
        analyse(
            config["aircraft"],
            config["aero"],
            config["lattice"],
            config["scenario"],
            study.design_point("baseline"),
        )
        best = min(best, time.perf_counter() - start)
    print(f"one aero job's physics (analyse, baseline): {best:.3f} s, best of {args.repeat}")


if __name__ == "__main__":
    main()
