"""Table 2 anchoring by increments (msda.aircraft.anchoring, docs/method.md#table-2-anchoring):
the baseline equals the paper's Table 2 exactly; every perturbed geometry's increment, in
dimensional form, equals msda's own; and the anchoring carries into every table the flight
model reads, so that JSBSim flying the anchored baseline has Table 2's derivatives (probed in
JSBSim, as tests/test_trim.py probes msda's own)."""

import math

import numpy as np
import pytest
from test_sideslip import total, value

from msda.aircraft import aero, anchoring
from msda.aircraft import jsbsim_model as jm
from msda.config import check
from msda.flight import restart as R
from msda.qualities import probes

#: The paper's Table 2 as printed (J. Aircraft 49(3), 2012): per rad, the three control
#: derivatives per degree. Restated here so the test does not read its reference from the
#: config it checks.
PRINTED = {
    "CLa": 5.27,
    "CL0": 0.296,
    "Cma": -0.541,
    "Cm0": 0.134,
    "Cmq": -33.9,
    "Cmde": -0.0422 * 180.0 / math.pi,
    "Cnb": 0.0454,
    "Clb": -0.119,
    "Clp": -0.559,
    "Clda": -0.00457 * 180.0 / math.pi,
    "Cnr": -0.132,
    "Cndr": 0.00138 * 180.0 / math.pi,
}


@pytest.fixture(scope="module")
def table2(base_config):
    return anchoring.table2_per_rad(base_config["published"]["table2"])


@pytest.fixture(scope="module")
def wide_wing(base_config):
    c = base_config
    design = check(c).design_point("wing_span_high")
    return aero.analyse(c["aircraft"], c["aero"], c["lattice"], c["scenario"], design)


def test_the_config_holds_table2_as_printed(table2):
    assert table2 == pytest.approx(PRINTED, rel=1e-15)


def test_the_anchored_baseline_is_table2(baseline_model, table2):
    d = baseline_model.derivatives
    anchored = anchoring.anchored_derivatives(d, d, table2)
    for key, printed in PRINTED.items():
        assert anchored[key] == pytest.approx(printed, rel=1e-12), key
    untouched = set(d) - set(PRINTED) - {"cnb_over_clb"}
    assert all(anchored[k] == d[k] for k in untouched)
    assert anchored["cnb_over_clb"] == pytest.approx(0.0454 / 0.119)


def test_a_perturbed_geometrys_dimensional_increment_is_msdas(baseline_model, wide_wing, table2):
    """wing_span_high changes S and b: the increment of ``C q S b`` (``S b^2`` for the rate
    derivatives) from the baseline is msda's own; a coefficient increment would not be."""
    base, wide = baseline_model.derivatives, wide_wing.derivatives
    anchored = anchoring.anchored_derivatives(wide, base, table2)

    def product(d, kind):
        s, c, b = d["sref_ft2"], d["cref_ft"], d["bref_ft"]
        return {"S": s, "Sc": s * c, "Sb": s * b, "Scc": s * c * c, "Sbb": s * b * b}[kind]

    for key, kind in anchoring.REFERENCE.items():
        own = (wide[key] * product(wide, kind)) - base[key] * product(base, kind)
        of_anchored = anchored[key] * product(wide, kind) - table2[key] * product(base, kind)
        assert of_anchored == pytest.approx(own, rel=1e-10, abs=1e-12), key
    # the span moves b, so a coefficient increment differs from the dimensional one
    assert anchored["Cnb"] - table2["Cnb"] != pytest.approx(wide["Cnb"] - base["Cnb"], rel=1e-3)


@pytest.fixture(scope="module")
def anchored_tables(baseline_model, table2):
    d = baseline_model.derivatives
    return anchoring.anchored_tables(jm.AeroTables.of(baseline_model), d, table2)


def test_the_polar_passes_through_the_anchored_lift_line_and_keeps_its_stall(
    anchored_tables, baseline_model
):
    polar = anchored_tables.polar
    alpha, cl = np.asarray(polar["alpha_deg"]), np.asarray(polar["CL"])
    zero = int(np.argmin(np.abs(alpha)))
    assert alpha[zero] == 0.0 and cl[zero] == pytest.approx(0.296, abs=2e-4)
    slope = (cl[zero + 2] - cl[zero - 2]) / math.radians(alpha[zero + 2] - alpha[zero - 2])
    assert slope == pytest.approx(5.27, rel=2e-3)
    own = baseline_model.polar
    assert alpha[np.argmax(cl)] == own["alpha_deg"][np.argmax(own["CL"])]  # the stall's angle
    # the drag follows the lift through the polar's CD(CL), CD0 + k CL^2 where the flow is
    # attached (the stall blend's tail adds 2e-4 of it there)
    d = baseline_model.derivatives
    k = 1.0 / (math.pi * d["bref_ft"] ** 2 / d["sref_ft2"] * d["e_oswald"])
    attached = np.abs(alpha) <= 4.0
    cd = np.asarray(polar["CD"])[attached]
    assert cd == pytest.approx(d["CD0"] + k * cl[attached] ** 2, rel=1e-3)


def test_the_sideslip_tables_pass_through_the_anchored_slopes(
    anchored_tables, baseline_model, base_config
):
    """At the start's alpha the tables' slopes at zero are Table 2's Cl_beta, Cn_beta and
    Cn_dr (within the 1 % the tables keep to their own derivatives); msda's Cl_dr stays."""
    step = base_config["aero"]["beta_deg"][1]
    rudder_step = base_config["aero"]["rudder_deg"][1]
    alpha = baseline_model.derivatives["alpha_ref_deg"]
    model = anchored_tables
    for column, printed in (("Cl_s", PRINTED["Clb"]), ("Cn_s", PRINTED["Cnb"])):
        hi, lo = (total(model, column, alpha, b) for b in (step, -step))
        assert (hi - lo) / (2.0 * math.radians(step)) == pytest.approx(printed, rel=0.01)
    for column, expected in (
        ("Cn_s", PRINTED["Cndr"]),
        ("Cl_s", baseline_model.derivatives["Cldr"]),
    ):
        hi, lo = (
            value(model.fin, column, alpha_deg=alpha, beta_deg=0.0, rudder_deg=r)
            for r in (rudder_step, -rudder_step)
        )
        assert (hi - lo) / (2.0 * math.radians(rudder_step)) == pytest.approx(expected, rel=0.01)


def test_jsbsim_flies_table2_on_the_anchored_baseline(
    baseline_model, base_config, table2, tmp_path
):
    """The anchored baseline built and trimmed as the flight_model rule builds it
    (`msda.flight.flight_model.build_flight_model` with an anchor), its derivatives probed in
    JSBSim at the trim: Table 2's, within the 0.65 % the flight model keeps to the aero
    stage's own (tests/test_trim.py), the scalar ones to 0.1 %."""
    from msda.aircraft.interface import aircraft_folder
    from msda.flight.flight_model import Anchor, build_flight_model

    c, m = base_config, baseline_model
    fdm, start, tables = build_flight_model(
        aircraft_folder(tmp_path, "anchored"),
        jm.AeroTables.of(m),
        m.geometry,
        m.mass.groups,
        c["aircraft"],
        c["scenario"],
        c["flight"]["dt_s"],
        Anchor(m.derivatives, table2),
    )
    assert start.converged
    assert tables.derivatives["alpha_ref_deg"] == pytest.approx(start.alpha_deg, abs=0.01)
    R.apply_trim(fdm, start)
    d = probes.stability_derivatives(fdm, start)
    for key in ("Cma", "Cmq", "Cmde", "Clda"):
        assert d[key] == pytest.approx(PRINTED[key], rel=1e-3), key
    for key in ("CLa", "Clb", "Cnb", "Clp", "Cnr", "Cndr"):
        assert d[key] == pytest.approx(PRINTED[key], rel=0.0065), key


def _lateral_functions(tables, alphas):
    """Each lateral table the flight model interpolates, evaluated at ``alphas``."""
    return {
        key: np.interp(alphas, a, v)
        for key, (a, v) in jm.lateral_tables(tables.derivatives, tables.alpha_sweep).items()
    }


def test_anchoring_no_entry_is_msdas_own_aircraft(baseline_model, table2):
    own = jm.AeroTables.of(baseline_model)
    assert anchoring.anchored_tables(own, own.derivatives, {}) is own


def test_the_lateral_tables_no_entry_anchors_keep_msdas_values_at_every_alpha(
    anchored_tables, baseline_model
):
    """The tables of the rate and side-force derivatives Table 2 does not hold are msda's
    own, its point at alpha_ref included, although the anchored row sits at the start's
    alpha: as functions of alpha they are unchanged (inserting a point on a piecewise-linear
    table does not move it). The row first written moved msda's alpha_ref values to the
    start's alpha."""
    own = jm.AeroTables.of(baseline_model)
    alphas = np.linspace(-8.0, 16.0, 241)
    mine, anchored = _lateral_functions(own, alphas), _lateral_functions(anchored_tables, alphas)
    assert anchored_tables.derivatives["alpha_ref_deg"] != own.derivatives["alpha_ref_deg"]
    for key in ("CYb", "CYp", "Cnp", "CYr", "Clr"):
        assert anchored[key] == pytest.approx(mine[key], rel=1e-12, abs=1e-15), key
    # the anchored rate tables are msda's, offset by the anchored increment at the start
    start = anchored_tables.derivatives["alpha_ref_deg"]
    for key in ("Clp", "Cnr"):
        shift = anchored[key] - mine[key]
        assert shift == pytest.approx(np.full_like(shift, shift[0]), abs=1e-12), key
        assert np.interp(start, alphas, anchored[key]) == pytest.approx(PRINTED[key], rel=1e-6)


@pytest.mark.parametrize("entry", ["Cma", "Clb", "Cnr", "CL0"])
def test_one_entry_anchored_changes_only_what_it_touches(baseline_model, table2, entry):
    """The attribution of a model difference to one Table 2 entry anchors that entry alone:
    its derivative is Table 2's, every other derivative and every table it does not touch
    is msda's own."""
    own = jm.AeroTables.of(baseline_model)
    d = own.derivatives
    one = anchoring.anchored_tables(own, d, {entry: table2[entry]})
    assert one.derivatives[entry] == pytest.approx(PRINTED[entry], rel=1e-9)
    scalars = [k for k in jm.SCALARS if k != entry]
    assert [one.derivatives[k] for k in scalars] == [d[k] for k in scalars]
    alphas = np.linspace(-8.0, 16.0, 241)
    mine, theirs = _lateral_functions(own, alphas), _lateral_functions(one, alphas)
    rate = {"Clb": "Clb", "Cnr": "Cnr"}.get(entry)
    for key in jm.LATERAL:
        if key != rate:
            assert theirs[key] == pytest.approx(mine[key], rel=1e-12, abs=1e-15), key
    touches_polar = entry in ("CL0", "CLa")
    for column in ("CL", "CD"):
        same = np.array_equal(np.asarray(one.polar[column]), np.asarray(own.polar[column]))
        assert same != touches_polar, column
    for table, mine_table in ((one.alpha_beta, own.alpha_beta), (one.fin, own.fin)):
        for column in ("CD_s", "CY", "CL_s", "Cm"):
            assert np.array_equal(table[column], np.asarray(mine_table[column], float))
        rolls = np.array_equal(table["Cl_s"], np.asarray(mine_table["Cl_s"], float))
        assert rolls != (entry == "Clb")
        assert np.array_equal(table["Cn_s"], np.asarray(mine_table["Cn_s"], float))


def test_an_unknown_entry_is_refused(baseline_model):
    d = baseline_model.derivatives
    with pytest.raises(ValueError, match="not Table 2 entries: \\['CYb'\\]"):
        anchoring.anchored_derivatives(d, d, {"CYb": -0.5})
