"""Rule flying_qualities: one geometry's modes and their MIL-F-8785C levels at wings-level
trim, its stall speed, minimum control speeds and climb rates (msda.qualities.flying_qualities)."""

import time

import pandas as pd

from msda import joblog
from msda.aircraft.geometry import build
from msda.aircraft.interface import control_limits_from_config
from msda.aircraft.jsbsim_model import propulsion_from_config
from msda.flight.scenario import Scenario
from msda.flight.simulate import load_fdm
from msda.qualities.flying_qualities import Checks, assess, cg_shift_ft
from msda.tables import read_table, write_table

log = joblog.start(snakemake.log[0])
p = snakemake.params
name = snakemake.wildcards.geometry
start = time.perf_counter()
fdm = load_fdm(snakemake.input.aircraft, p.flight["dt_s"])
checks = Checks.from_config(p.checks, p.aircraft)
derivatives = read_table(snakemake.input.derivatives).iloc[0]
shift = cg_shift_ft(
    build(p.aircraft, p.design), derivatives["cg_x_ft"], checks.vmca_cg_mac_fraction
)
row = assess(
    fdm,
    propulsion_from_config(p.aircraft, p.scenario).governor,
    control_limits_from_config(p.aircraft),
    Scenario.from_config(p.scenario),
    checks,
    shift,
)
write_table(pd.DataFrame([{"geometry": name, **row}]), snakemake.output[0], {"geometry": name})
log.info(
    "%s: Dutch roll zeta %.4f wn %.3f rad/s, VS %.1f KCAS, VMCA left %.1f right %.1f KCAS "
    "(%s critical), climb %.0f / %.0f ft/min, %.1f s",
    name,
    row["dr_zeta"],
    row["dr_wn_rad_s"],
    row["vs_kcas"],
    row["vmca_left_kcas"],
    row["vmca_right_kcas"],
    row["critical_engine"],
    row["climb_both_fpm"],
    row["climb_one_fpm"],
    time.perf_counter() - start,
)
