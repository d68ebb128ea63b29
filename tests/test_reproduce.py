"""The multi-seed report on a tiny config: seeds trained, finished runs reused, mean and spread computed; two
seeds trained side by side (--jobs 2) give the same report."""

import dataclasses
import json
import time

import jax
import numpy as np
import pytest

from lgc_jax.config import TrainConfig
from lgc_jax.research import reproduce
from tests.test_train import TINY

QUICK = dataclasses.replace(
    TINY,
    data=dataclasses.replace(TINY.data, test=("MH_04_difficult",)),
    train=TrainConfig(epochs=4, val_every=2, checkpoint_every=2),
)


@pytest.fixture(scope="module")
def one_job(tmp_path_factory, data_dir):
    """(folder, result) of the report of seeds 0 and 1 trained one after the other in this process."""
    tmp_path = tmp_path_factory.mktemp("one_job")
    with jax.enable_x64(True):
        return tmp_path, reproduce.reproduce(QUICK, [0, 1], tmp_path / "runs", tmp_path / "report", data_dir, quiet=True)


def test_runs_ranked_by_their_validation_figure(one_job):
    """What a validation-chosen ensemble takes its members from: each run's best logged figure, lowest first."""
    from lgc_jax import runs

    _, result = one_job
    best = {d: min(m["val_loss"] for m in runs.read_metrics(d) if "val_loss" in m) for d in result["runs"]}
    ranked = reproduce.ranked_by_validation(result["runs"], "loss")
    assert [str(d) for d, _ in ranked] == sorted(best, key=best.get)
    assert [v for _, v in ranked] == sorted(best.values()) and ranked[0][1] < ranked[1][1]


def test_two_seeds_reported_with_mean_and_spread(one_job, data_dir):
    tmp_path, result = one_job
    stats = result["lgc_net"]["MH_04_difficult"]
    per_seed = [result["full"][f"seed{s}"]["MH_04_difficult"]["aoe_deg"] for s in (0, 1)]
    assert per_seed[0] != per_seed[1]  # different seeds, different models
    assert stats["per_seed"] == per_seed
    assert stats["mean"] == pytest.approx(np.mean(per_seed)) and stats["std"] == pytest.approx(np.std(per_seed, ddof=1))
    assert result["paper"]["MH_04_difficult"] == 1.32
    assert result["baselines"]["raw"]["MH_04_difficult"] == pytest.approx(130.33, abs=0.05)
    saved = json.loads((tmp_path / "report" / "reproduce.json").read_text())
    assert saved["lgc_net"]["average"]["mean"] == pytest.approx(result["lgc_net"]["average"]["mean"])
    md = (tmp_path / "report" / "reproduce.md").read_text()
    assert "| MH_04_difficult |" in md and "+-" in md
    # A second call reuses the finished runs: nothing is retrained (the metrics files are untouched).
    metrics = (tmp_path / "runs" / "euroc-seed0" / "metrics.jsonl").read_text()
    assert reproduce.is_finished(tmp_path / "runs" / "euroc-seed0", 4)
    with jax.enable_x64(True):
        again = reproduce.reproduce(QUICK, [0, 1], tmp_path / "runs", tmp_path / "report2", data_dir, quiet=True)
    assert (tmp_path / "runs" / "euroc-seed0" / "metrics.jsonl").read_text() == metrics
    assert again["lgc_net"] == result["lgc_net"]


def test_two_jobs_train_the_seeds_side_by_side_into_the_same_report(one_job, tmp_path, data_dir):
    """Two ``lgc-jax train`` processes at once: the same models (the same report, to the digit) as one job."""
    sequential, _ = one_job
    with jax.enable_x64(True):
        result = reproduce.reproduce(QUICK, [0, 1], tmp_path / "runs", tmp_path / "report", data_dir, quiet=True, jobs=2)
    assert (tmp_path / "report" / "reproduce.md").read_text() == (sequential / "report" / "reproduce.md").read_text()
    assert result["best_epochs"] == json.loads((sequential / "report" / "reproduce.json").read_text())["best_epochs"]
    runs_dir = tmp_path / "runs"
    assert all((runs_dir / f"euroc-seed{s}.log").is_file() and reproduce.is_finished(runs_dir / f"euroc-seed{s}", 4) for s in (0, 1))
    # Side by side: each run started before the other one's last metrics line was written.
    started = {s: time.mktime(time.strptime(json.loads((runs_dir / f"euroc-seed{s}" / "run.json").read_text())["started"],
                                             "%Y-%m-%dT%H:%M:%S%z")) for s in (0, 1)}  # fmt: skip
    ended = {s: (runs_dir / f"euroc-seed{s}" / "metrics.jsonl").stat().st_mtime for s in (0, 1)}
    assert started[0] <= ended[1] and started[1] <= ended[0]


def test_ablation_table_has_one_row_per_change_and_shared_rows_once(one_job, tmp_path):
    """The beyond recipe and one change of it (``reproduce --change``): each gets its learned rows with the
    settings it changed, while the rows no recipe changes (the raw gyro, its estimator, the oracle) appear once."""
    _, result = one_job
    stats = result["rows"]["lgc_net"]
    seqs = list(stats)
    single = {"raw": result["single"]["raw"], "raw+online": {q: 3.0 for q in seqs}, "oracle_bias": {q: 0.5 for q in seqs}}
    paths = []
    for recipe, settings in (("beyond", []), ("beyond-no_debias", ["loss.debias=false"])):
        rep = dict(result, recipe=recipe, settings=settings, single=single)
        paths.append(tmp_path / f"{recipe}.json")
        paths[-1].write_text(json.dumps(rep))
    table = reproduce.ablation_markdown("euroc", paths)
    rows = [line for line in table.splitlines() if line.startswith("| ")]
    assert sum("`beyond: lgc_net`" in r for r in rows) == 1
    (changed,) = [r for r in rows if "`beyond-no_debias: lgc_net`" in r]
    assert "with loss.debias=false" in changed and "2 seeds" in changed
    assert f"{stats['average']['mean']:.2f} +- {stats['average']['std']:.2f}" in changed
    for shared in ("`raw`", "`raw+online`", "`oracle_bias`"):
        assert sum(shared in r for r in rows) == 1, shared
    # What each logged validation figure would have kept: for the figure the runs selected on, their epochs.
    assert result["epoch_chosen_by"]["loss"] == [b["epoch"] for b in result["best_epochs"]]
    assert f"- `beyond`: loss {result['epoch_chosen_by']['loss']}" in table


def test_ablation_sources_find_each_estimator_version_scored_on_the_test(tmp_path):
    """``reports/<dataset>-v<version>/results.json`` (``score_estimator``) give a row for each form that version
    changed, in version order (v9 before v10), and nothing else: not the raw gyro's own rows, not a form carried
    over unchanged, not ``<dataset>-validation-top5``."""
    aoe = lambda x: {"MH_02_easy": {"aoe_deg": x}}
    tables = {
        "euroc-v10": {"v10+online": aoe(2.0), "v10+attitude": aoe(1.9)},
        "euroc-v9": {"raw": aoe(120.0), "v9+online": aoe(2.0), "v9+attitude": aoe(2.1), "raw+online": aoe(2.0)},
        "euroc-validation-top5": {"ensemble+online": aoe(3.0)},
        "tumvi-v9.1": {"v9.1+online": aoe(1.4)},
    }
    for folder, table in tables.items():
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "results.json").write_text(json.dumps(table))
    reports, results = reproduce.ablation_sources(tmp_path, "euroc")
    assert reports == []
    assert [(path.parent.name, label, methods) for path, label, methods in results] == [
        ("euroc-validation-top5", "5 runs of lowest validation figure (ensemble_by_validation)", [f"ensemble+{f}" for f in reproduce.FORMS]),
        ("euroc-v9", "no network, estimator v9", ["v9+online", "v9+attitude"]),
        ("euroc-v10", "no network, estimator v10", ["v10+attitude"]),
    ]
