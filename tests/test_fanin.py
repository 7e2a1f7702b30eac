"""The fan-in: expected values by hand sums, sensitivities against functions with known
derivatives, reachability on textbook systems, and the manifest's verification."""

import json
import math

import numpy as np
import pandas as pd
import pytest

from msda.linear.reachability import available_inputs, reachability, scaled
from msda.reliability.expected import expected_table, performance_table
from msda.reliability.sensitivity import difference, normalized, sensitivity_table
from msda.report.manifest import seal, verify, write_manifest


def _probabilities(rows):
    return pd.DataFrame(rows, columns=["state", "duration_h", "perturbed", "rate_factor", "p"])


def test_expected_values_equal_hand_sums():
    performance = pd.DataFrame(
        {
            "geometry": ["g"] * 3,
            "state": ["N", "S1", "S2"],
            "ps_fpm": [2000.0, 300.0, -100.0],
            "phi_dev_deg": [0.1, 2.0, 40.0],
            "safe": [True, True, False],
        }
    )
    p = _probabilities(
        [("N", 8.0, "none", 1.0, 0.7), ("S1", 8.0, "none", 1.0, 0.2), ("S2", 8.0, "none", 1.0, 0.1)]
    )
    row = expected_table(performance, p, "g").iloc[0]
    assert row["eg_ps_fpm"] == pytest.approx(0.7 * 2000 + 0.2 * 300 - 0.1 * 100)
    assert row["eg_phi_dev_deg"] == pytest.approx(0.7 * 0.1 + 0.2 * 2.0 + 0.1 * 40.0)
    assert row["ea"] == pytest.approx(0.7 + 0.2)


def test_a_nan_in_the_performance_table_is_refused():
    performance = pd.DataFrame(
        {
            "geometry": ["g"] * 2,
            "state": ["N", "S1"],
            "ps_fpm": [1.0, math.nan],
            "phi_dev_deg": [0.0, 0.0],
            "safe": [True, False],
        }
    )
    p = _probabilities([("N", 8.0, "none", 1.0, 0.5), ("S1", 8.0, "none", 1.0, 0.5)])
    with pytest.raises(ValueError, match="S1"):
        expected_table(performance, p, "g")


def test_performance_table_names_a_missing_case():
    summary = pd.DataFrame(
        [
            {
                "geometry": "g",
                "state": "N",
                "ps_fpm": 1.0,
                "phi_dev_deg": 0.0,
                "phi_dev_max_deg": 0.0,
                "bank_mean_deg": 30.0,
                "safe": True,
                "departed": False,
                "reason": "",
            }
        ]
    )
    with pytest.raises(ValueError, match=r"\('g', 'S1'\)"):
        performance_table([summary], ["g"], ["N", "S1"])


def test_difference_is_the_secant_slope_at_asymmetric_levels():
    # for a quadratic the secant slope is exact: (f(b) - f(a)) / (b - a) = a + b for x^2
    assert difference(0.9**2, 1.3**2, 0.9, 1.3) == pytest.approx(2.2)
    assert normalized(2.2, 1.0, 1.0) == pytest.approx(2.2)
    assert math.isnan(normalized(1.0, 1.0, 0.0))
    with pytest.raises(ValueError):
        difference(1.0, 2.0, 3.0, 3.0)


def test_sensitivity_table_against_known_derivatives():
    """E linear in a design variable (asymmetric levels) and in a failure rate."""
    levels = {"low": 49.05, "baseline": 54.0, "high": 59.95, "unit": "ft"}

    def e(x):  # d/dx = 3 at every x
        return 3.0 * x + 2.0

    rate = 2e-6
    rows = []
    for geometry, x in (("baseline", 54.0), ("wing_span_low", 49.05), ("wing_span_high", 59.95)):
        rows.append(
            {
                "geometry": geometry,
                "perturbed": "none",
                "rate_factor": 1.0,
                "duration_h": 8.0,
                "eg_ps_fpm": e(x),
                "eg_phi_dev_deg": 1.0,
                "ea": 0.5,
            }
        )
    for factor in (0.9, 1.1):  # E = 1 - 1000 * rate, d/d(rate) = -1000
        rows.append(
            {
                "geometry": "baseline",
                "perturbed": "rudder",
                "rate_factor": factor,
                "duration_h": 8.0,
                "eg_ps_fpm": e(54.0),
                "eg_phi_dev_deg": 1.0,
                "ea": 1.0 - 1000.0 * factor * rate,
            }
        )
    table = sensitivity_table(
        pd.DataFrame(rows), {"wing_span": levels}, {"rudder": rate}, "baseline"
    )
    span = table[(table["variable"] == "wing_span") & (table["metric"] == "eg_ps")].iloc[0]
    assert span["derivative"] == pytest.approx(3.0)
    assert span["sensitivity_normalized"] == pytest.approx(3.0 * 54.0 / e(54.0))
    assert span["unit"] == "ft/min per ft"
    rudder = table[(table["variable"] == "rudder_rate") & (table["metric"] == "ea")].iloc[0]
    assert rudder["derivative"] == pytest.approx(-1000.0)
    assert rudder["x_low"] == pytest.approx(0.9 * rate) and rudder["x_high"] == pytest.approx(
        1.1 * rate
    )
    flat = table[(table["variable"] == "wing_span") & (table["metric"] == "eg_phi_dev")].iloc[0]
    assert flat["derivative"] == 0.0


def test_reachability_of_a_controllable_chain():
    a = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])  # triple integrator
    b = np.array([[0.0], [0.0], [1.0]])
    r = reachability(a, b, 1e-9)
    assert (r.n, r.rank, r.decoupling_zeros) == (3, 3, ()) and r.reachable
    assert r.pbh_margin > 1e-3 and r.distance > 1e-3


def test_reachability_of_an_uncontrollable_pair_finds_its_decoupling_zero():
    a = np.diag([-1.0, -2.0])  # the input reaches only the first mode
    b = np.array([[1.0], [0.0]])
    r = reachability(a, b, 1e-9)
    assert r.rank == 1 and not r.reachable
    assert r.decoupling_zeros == (complex(-2.0),)
    assert r.pbh_margin < 1e-12 and r.distance < 1e-12
    assert r.distance_at == pytest.approx(-2.0)


def test_no_input_reaches_nothing():
    r = reachability(np.diag([-1.0, 0.5]), np.zeros((2, 0)), 1e-9)
    assert r.rank == 0 and len(r.decoupling_zeros) == 2 and not r.reachable


def test_scaling_is_a_similarity_transform():
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(4, 4)), rng.normal(size=(4, 2))
    tx, tu = np.array([10.0, 0.1, 1.0, 100.0]), np.array([0.3, 1.0])
    a_s, b_s = scaled(a, b, tx, tu)
    np.testing.assert_allclose(
        np.sort_complex(np.linalg.eigvals(a_s)), np.sort_complex(np.linalg.eigvals(a)), rtol=1e-10
    )
    np.testing.assert_allclose(b_s, np.diag(1 / tx) @ b @ np.diag(tu))


def test_available_inputs_follow_the_failed_components():
    effectors = {"aileron": ["aileron"], "rudder": ["rudder"], "differential_thrust": ["engine"]}
    assert available_inputs(frozenset(), effectors) == [
        "elevator",
        "aileron",
        "rudder",
        "differential_thrust",
    ]
    assert available_inputs(frozenset({"aileron", "engine"}), effectors) == ["elevator", "rudder"]


def _results_folder(tmp_path):
    """A small results folder as the workflow leaves it, with its manifest."""
    results = tmp_path / "results"
    (results / "gains" / "g").mkdir(parents=True)
    (results / "aircraft" / "g" / "Systems").mkdir(parents=True)
    (results / "logs").mkdir()
    (results / "gains" / "g" / "N.parquet").write_bytes(b"gains")
    (results / "aircraft" / "g" / "g.xml").write_text("<fdm_config/>")
    (results / "aircraft" / "g" / "Systems" / "ap.xml").write_text("<system/>")
    (results / "summary.md").write_text("# summary\n")
    (results / "stale.md").write_text("left by another config\n")
    (results / "logs" / "x.log").write_text("not covered")
    expected = ["gains/g/N.parquet", "aircraft/g/", "summary.md"]
    write_manifest(results, {"seed": 1}, tmp_path, expected)
    return results


CLEAN = {"changed": [], "missing": [], "unlisted": [], "symlinks": [], "unexpected": ["stale.md"]}


def test_a_copied_results_folder_verifies_and_names_a_changed_file(tmp_path):
    import shutil

    results = _results_folder(tmp_path)
    copy = tmp_path / "elsewhere" / "results"
    shutil.copytree(results, copy)
    assert verify(copy) == CLEAN
    (copy / "summary.md").write_text("# edited\n")
    (copy / "gains" / "g" / "N.parquet").unlink()
    (copy / "logs" / "x.log").write_text("logs are not covered")
    (copy / "extra.txt").write_text("new")
    found = verify(copy)
    assert found == {
        **CLEAN,
        "changed": ["summary.md"],
        "missing": ["gains/g/N.parquet"],
        "unlisted": ["extra.txt"],
    }
    with pytest.raises(FileNotFoundError, match="no manifest"):
        verify(tmp_path)


def test_checks_table_sets_the_baseline_beside_the_published_figures(base_config):
    from msda.report.checks import checks_table

    fq = pd.DataFrame(
        [
            {
                "geometry": "other",
                "vs_kcas": 1.0,
                "vmca_kcas": 1.0,
                "climb_both_fpm": 1.0,
                "climb_one_fpm": 1.0,
                "critical_engine": "left",
            },
            {
                "geometry": "baseline",
                "vs_kcas": 107.2,
                "vmca_kcas": 91.0,
                "climb_both_fpm": 2690.0,
                "climb_one_fpm": 700.0,
                "critical_engine": "left",
            },
        ]
    )
    table = checks_table(fq, base_config["checks"], "baseline").set_index("check")
    vs = table.loc["stall speed, 1-g, flaps up, idle"]
    assert vs["residual_percent"] == pytest.approx(100 * (107.2 / 102.0 - 1))  # +5.1 %
    assert not vs["within_target"]
    assert table.loc["VMCA, critical engine", "residual_percent"] == 0.0
    both = table.loc["climb rate, both engines"]
    assert both["published"] == 2450.0 and both["within_target"]  # +9.8 %
    one = table.loc["climb rate, one engine inoperative (feathered)"]
    assert one["residual_percent"] == pytest.approx(100 * (700 / 740 - 1)) and one["within_target"]


def test_an_expected_output_absent_from_the_manifest_is_missing(tmp_path):
    """A manifest that lists only what was there (an incomplete folder) still names what the
    workflow should have made: a folder output emptied, a file never made."""
    import shutil

    results = _results_folder(tmp_path)
    shutil.rmtree(results / "aircraft" / "g")
    (results / "gains" / "g" / "N.parquet").unlink()
    manifest = json.loads((results / "manifest.json").read_text())
    manifest["files"] = {k: v for k, v in manifest["files"].items() if k.startswith("summ")}
    manifest["seal"] = seal(manifest)
    (results / "manifest.json").write_text(json.dumps(manifest))
    assert verify(results)["missing"] == ["aircraft/g/", "gains/g/N.parquet"]


def test_the_manifest_seal_protects_its_config_and_revision(tmp_path):
    results = _results_folder(tmp_path)
    for field, value in (("config", {"seed": 2}), ("git_revision", "0" * 40)):
        manifest = json.loads((results / "manifest.json").read_text())
        original = dict(manifest)
        manifest[field] = value
        (results / "manifest.json").write_text(json.dumps(manifest))
        (changed,) = verify(results)["changed"]
        assert changed.startswith("manifest.json") and "seal" in changed
        (results / "manifest.json").write_text(json.dumps(original))
        assert verify(results)["changed"] == []


def test_a_symlink_is_reported_and_never_followed(tmp_path):
    """A listed file replaced by a link to a file outside the folder with the same bytes: the
    content would match if the link were followed; it is a mismatch instead."""
    results = _results_folder(tmp_path)
    outside = tmp_path / "outside.md"
    outside.write_text("# summary\n")
    (results / "summary.md").unlink()
    (results / "summary.md").symlink_to(outside)
    (results / "aircraft" / "g" / "Systems").rename(tmp_path / "Systems")
    (results / "aircraft" / "g" / "Systems").symlink_to(tmp_path / "Systems")
    found = verify(results)
    assert found["symlinks"] == ["aircraft/g/Systems", "summary.md"]
    assert found["missing"] == ["aircraft/g/Systems/ap.xml", "summary.md"]


def _study_with_a_variant(tmp_path):
    """A main results folder and one variant's beside it, as the workflow writes them: the
    variant reran the gains and read the main model's aircraft and summary."""
    from msda.report.manifest import verify_study

    results = _results_folder(tmp_path)
    (results / "stale.md").unlink()
    config = {"seed": 1, "variants": {"v": {"seed": 2}}}
    write_manifest(results, config, tmp_path, ["gains/g/N.parquet", "aircraft/g/", "summary.md"],
                   excluded=["variants"])  # fmt: skip
    variant = results / "variants" / "v"
    (variant / "gains" / "g").mkdir(parents=True)
    (variant / "gains" / "g" / "N.parquet").write_bytes(b"other gains")
    write_manifest(variant, {"seed": 2}, tmp_path, ["gains/g/N.parquet"],
                   reads=["aircraft/g", "summary.md"], reads_root=results)  # fmt: skip
    (results / "variants" / "comparison.parquet").write_bytes(b"both")
    write_manifest(results / "variants", config, tmp_path, ["comparison.parquet"],
                   reads=["gains/g/N.parquet", "variants/v/gains/g/N.parquet"],
                   reads_root=results, excluded=["v"])  # fmt: skip
    assert verify_study(results) == {**CLEAN, "unexpected": []}
    return results


def test_a_variants_manifest_covers_what_it_read_from_results(tmp_path):
    """The main manifest does not cover results/variants/ (written at the same time); the
    variant's covers its files and the checksums of what it read from results/, so a
    tampered shared input fails the variant (and the main model, which made it)."""
    from msda.report.manifest import read_manifest, verify_study

    results = _study_with_a_variant(tmp_path)
    variant = read_manifest(results / "variants" / "v")
    assert variant["reads_from"] == "../.."
    assert sorted(variant["reads"]) == [
        "aircraft/g/Systems/ap.xml",
        "aircraft/g/g.xml",
        "summary.md",
    ]
    assert "variants/v/gains/g/N.parquet" not in read_manifest(results)["files"]
    (results / "aircraft" / "g" / "g.xml").write_text("<fdm_config tampered='1'/>")
    assert verify(results / "variants" / "v")["changed"] == ["../../aircraft/g/g.xml"]
    found = verify_study(results)
    assert found["changed"] == [
        "aircraft/g/g.xml",
        "aircraft/g/g.xml (read by variants/v/)",
    ]
    (results / "variants" / "v" / "gains" / "g" / "N.parquet").write_bytes(b"edited")
    found = verify_study(results)
    assert "variants/v/gains/g/N.parquet" in found["changed"]
    assert "variants/v/gains/g/N.parquet (read by variants/)" in found["changed"]


def test_a_variant_folder_without_its_manifest_is_missing(tmp_path):
    from msda.report.manifest import verify_study

    results = _study_with_a_variant(tmp_path)
    (results / "variants" / "v" / "manifest.json").unlink()
    assert verify_study(results)["missing"] == ["variants/v/manifest.json"]
    (results / "summary.md").unlink()
    assert verify_study(results)["missing"] == ["summary.md", "variants/v/manifest.json"]
