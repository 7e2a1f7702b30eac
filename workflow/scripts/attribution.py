"""Rule attribution: for the largest disagreements of every variant that anchors to the
paper's Table 2, which entry causes each, measured: that entry alone anchored, the case
built, tuned and flown in this job (msda.comparison.attribution)."""

import tempfile
import time

from msda import joblog
from msda.aircraft.anchoring import table2_per_rad
from msda.aircraft.geometry import build
from msda.aircraft.jsbsim_model import AeroTables
from msda.aircraft.mass import groups_from_table
from msda.comparison import attribution as A
from msda.flight.gains import read_gains
from msda.report.variant_comparison import disagreements
from msda.tables import read_table, write_table
from msda.timings import write_timings
from msda.variants import MAIN_ROOT, anchors_table2, models

log = joblog.start(snakemake.log[0])
p = snakemake.params
MODELS = models(p.config, p.schema)
main = MODELS[MAIN_ROOT]
settings_of = ("aircraft", "scenario", "flight", "tuning", "safety", "validity")
comparison = read_table(snakemake.input.comparison)
budget = p.config["comparison"]["attribution"]["max_measurements"]
count = p.config["comparison"]["attribution"]["disagreements"]
safety = p.config["safety"]
scales = {
    "ps_fpm": abs(safety["min_ps_fpm"]) or 1.0,
    "phi_dev_deg": abs(safety["max_phi_dev_deg"]) or 1.0,
}


def case_model(model, geometry):
    paths = p.aero[model.name]
    tables = {t: read_table(path) for t, path in paths[geometry].items()}
    return A.CaseModel(
        tables=AeroTables(
            derivatives=tables["derivatives"].iloc[0].to_dict(),
            alpha_sweep=tables["alpha_sweep"],
            polar=tables["polar"],
            alpha_beta=tables["alpha_beta"],
            fin=tables["fin"],
        ),
        geometry=build(model.config["aircraft"], model.study.design_point(geometry)),
        mass_groups=groups_from_table(tables["mass"]),
        baseline=read_table(paths["baseline"]["derivatives"]).iloc[0].to_dict(),
    )


cases = []  # (model, disagreement row, case model, ordered entries, Table 2 per rad)
for model in MODELS.values():
    if model is main or not anchors_table2(main, model):
        continue
    table2 = table2_per_rad(model.config["published"]["table2"])
    for rank, row in disagreements(comparison, model.name, count).iterrows():
        cm = case_model(model, row["geometry"])
        order = A.entry_order(cm.tables.derivatives, A.anchored_in(cm, table2))
        cases.append((model, rank + 1, row, cm, order, table2))
planned = A.plan([c[4] for c in cases], budget)
log.info("%d cases, %d measurements planned, budget %d", len(cases), len(planned), budget)
rows = []
started = time.perf_counter()
with tempfile.TemporaryDirectory(prefix="msda-attribution-") as workdir:
    for item in planned:
        model, rank, row, cm, _, table2 = cases[item.case]
        geometry, state = row["geometry"], row["state"]
        reference = {
            "main": {"ps_fpm": row["ps_fpm_main"], "phi_dev_deg": row["phi_dev_deg_main"]},
            "variant": {"ps_fpm": row["ps_fpm_variant"], "phi_dev_deg": row["phi_dev_deg_variant"]},
        }
        out = {
            "variant": model.name,
            "disagreement": rank,
            "geometry": geometry,
            "state": state,
            "entry": item.entry,
            "order": item.order,
            "measured": item.order is not None,
            "safe_main": bool(row["safe_main"]),
            "safe_variant": bool(row["safe_variant"]),
            "ps_main_fpm": row["ps_fpm_main"],
            "ps_variant_fpm": row["ps_fpm_variant"],
            "phi_dev_main_deg": row["phi_dev_deg_main"],
            "phi_dev_variant_deg": row["phi_dev_deg_variant"],
        }
        if item.order is None:
            knob = "comparison.attribution.max_measurements"
            rows.append(out | {"note": f"not measured: past the budget ({knob})"})
            continue
        warm = None
        if geometry != "baseline" and state in p.warm:
            warm = read_gains(p.warm[state])
        t0 = time.perf_counter()
        metrics = A.measure(
            workdir,
            geometry,
            cm,
            {item.entry: table2[item.entry]},
            model.study.state_entry(model.config, state),
            {k: model.config[k] for k in settings_of},
            warm,
        )
        measured = {"ps_fpm": metrics["ps_fpm"], "phi_dev_deg": metrics["phi_dev_deg"]}
        out |= {
            "ps_fpm": metrics["ps_fpm"],
            "phi_dev_deg": metrics["phi_dev_deg"],
            "safe": bool(metrics["safe"]),
            "departed": bool(metrics["departed"]),
            **A.fractions(reference["main"], reference["variant"], measured, scales),
            "note": "",
        }
        rows.append(out)
        log.info(
            "%s %s %s with %s anchored: Ps %.0f ft/min, phi_dev %.2f deg, safe %s, "
            "fraction %.2f (%.1f s)",
            model.name, geometry, state, item.entry, metrics["ps_fpm"], metrics["phi_dev_deg"],
            metrics["safe"], out["fraction"], time.perf_counter() - t0,
        )  # fmt: skip
write_table(A.attribution_table(rows), snakemake.output[0], {"scales": scales, "budget": budget})
write_timings(snakemake.log.timing, script_s=time.perf_counter() - started)
