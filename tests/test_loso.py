"""Leave-one-sequence-out: each sequence held out once, and no fold's choice (the estimator's prior, the network's
training and validation) ever sees its held-out sequence; the report's means and spreads against numpy."""

import dataclasses
import json
import shutil

import jax
import numpy as np
import pytest

from lgc_jax import bias, config, data, evaluate, losses, model, pretrained, runs
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.research import end_to_end, loso, tuning


def test_every_sequence_is_held_out_once():
    names = data.split_names("euroc", "all")
    fold_list = loso.folds("euroc")
    assert [f.held_out for f in fold_list] == names and len(names) == 11
    for f in fold_list:
        assert f.held_out not in f.others and sorted(f.others + (f.held_out,)) == sorted(names)


def test_no_fold_fits_anything_on_its_held_out_sequence(monkeypatch, data_dir, tmp_path):
    fitted_on, scored = {}, []

    def spy_refit(base, rates_of, windows, fits=None):
        fitted_on.setdefault(len(scored), []).append({w.name for w in windows})
        return base

    def spy_scores(methods, window):
        scored.append(window.name)
        return dict.fromkeys(methods, 1.0 + len(scored))

    monkeypatch.setattr(tuning, "refit_prior", spy_refit)
    monkeypatch.setattr(loso.evaluate, "aoe_of", spy_scores)
    result = loso.estimator_scores("tumvi", data_dir, log=lambda _: None)
    assert scored == data.split_names("tumvi", "all")
    for i, held_out in enumerate(scored):
        assert fitted_on[i] == [set(scored) - {held_out}]
    assert result["aoe"]["tuned+attitude"]["room3"] == 4.0  # the third fold's score, filed under its sequence

    trained = []
    monkeypatch.setattr(loso.train, "train", lambda cfg, folder, data_dir=None, resume=False: trained.append((cfg, folder)))
    cfg = config.load(config.ExperimentConfig, "experiments/configs/tumvi.yaml")
    loso.train_folds(cfg, tmp_path, seeds=[0, 1], epochs=7, data_dir=data_dir, only=["room2", "room5"])
    assert [(c.data.test, c.train.seed, c.train.epochs, f.name) for c, f in trained] == [
        (("room2",), 0, 7, "room2-seed0"), (("room5",), 0, 7, "room5-seed0"),
        (("room2",), 1, 7, "room2-seed1"), (("room5",), 1, 7, "room5-seed1")]  # seed by seed  # fmt: skip
    for c, _ in trained:  # trained and validated (the tails of its training sequences) on the others only
        assert c.data.train == tuple(n for n in data.split_names("tumvi", "all") if n != c.data.test[0])

    # A network trained through a filter that starts from the estimator's prior: EuRoC's attitude form has one,
    # fitted on sequences that folds hold out, so no fold is trained; TUM-VI's shrinks its prior to zero.
    def through_prior(dataset):
        loss = losses.LossConfig(through_filter=dataset, through_prior=True)
        return dataclasses.replace(config.load(config.ExperimentConfig, f"experiments/configs/{dataset}.yaml"), loss=loss)

    trained.clear()
    with pytest.raises(ValueError, match="prior fitted on sequences that some folds hold out"):
        loso.train_folds(through_prior("euroc"), tmp_path, seeds=[0], epochs=7, data_dir=data_dir)
    assert trained == []
    loso.train_folds(through_prior("tumvi"), tmp_path, seeds=[0], epochs=7, data_dir=data_dir, only=["room2"])
    assert [f.name for _, f in trained] == ["room2-seed0"]


@pytest.mark.parametrize("dataset", ["tumvi", "euroc"])
def test_a_filter_after_a_network_takes_the_velocity_trust_its_tails_score_best(monkeypatch, data_dir, dataset):
    """Each form with a velocity update gets the ``VELOCITY_TRUST`` factor with the lowest mean AOE over the tails
    (scored here by a stand-in that prefers a velocity_std of 4 m/s); a form without one (EuRoC's online) is left."""
    scores = []

    def fake_with_bias(method, estimator, form):
        return lambda window: getattr(estimator, form).velocity_std

    def fake_mean_aoe(windows, rates):
        scores.append(rates)
        return abs(rates[0] - 4.0)

    monkeypatch.setattr(tuning.evaluate, "with_bias", fake_with_bias)
    monkeypatch.setattr(tuning, "mean_aoe", fake_mean_aoe)
    base = bias.dataset_estimator(dataset)
    tail = data.load_sequences(dataset, "train", data_dir)[0].slice(20_000, 21_001)
    chosen = tuning.velocity_trust(base, evaluate.raw_gyro, [tail])
    moving = [form for form in base.forms if getattr(getattr(base, form, None), "velocity_std", 0.0)]
    assert moving and len(scores) == len(moving) * len(tuning.VELOCITY_TRUST)
    for form in moving:
        factors = [f for f in tuning.VELOCITY_TRUST if f]
        best = min(factors, key=lambda f: abs(getattr(base, form).velocity_std * f - 4.0))
        assert getattr(chosen, form).velocity_std == pytest.approx(getattr(base, form).velocity_std * best)
    assert chosen.offline == base.offline and (dataset != "euroc" or chosen.online == base.online)
    assert tuning.velocity_trust(base, evaluate.raw_gyro, []) is base


def test_a_network_s_filter_is_chosen_on_the_tails_it_did_not_train_on(monkeypatch, data_dir):
    """``fitted_to_network``: the prior refit on the whole sequences, the velocity trust on their tails from
    ``val_start`` (the network trained on the samples before); a network trained through the filter keeps it."""
    seen = {}
    monkeypatch.setattr(tuning, "refit_prior", lambda base, rates_of, windows: seen.setdefault("refit", windows) and base)
    monkeypatch.setattr(tuning, "velocity_trust", lambda est, rates_of, tails: seen.setdefault("tails", tails) and est)
    cfg = config.load(config.ExperimentConfig, "experiments/configs/tumvi.yaml")
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences("tumvi", "train", data_dir)]
    base = bias.dataset_estimator("tumvi")
    assert tuning.fitted_to_network(cfg, base, evaluate.raw_gyro, windows) is base
    assert seen["refit"] is windows and len(seen["tails"]) == len(windows)
    for window, tail in zip(windows, seen["tails"]):
        assert tail.t[0] == window.t[cfg.data.val_start] and tail.t[-1] <= window.t[-1]
    seen.clear()
    through = dataclasses.replace(cfg, loss=losses.LossConfig(through_filter="tumvi"))
    assert tuning.fitted_to_network(through, base, evaluate.raw_gyro, windows) is base and not seen


def test_training_split_folds_never_read_a_test_sequence_and_start_at_their_own_prior(monkeypatch, data_dir, tmp_path):
    """The shipping rule's protocol (``split="train"``): only training sequences are held out or trained on, and a
    network started at the prior starts at the raw gyro's mean ground-truth fit over its fold's own sequences."""
    train_names = data.split_names("tumvi", "train")
    fold_list = loso.folds("tumvi", "train")
    assert [f.held_out for f in fold_list] == train_names and all(set(f.others) < set(train_names) for f in fold_list)
    read, trained = [], []
    load = data.load_sequences
    monkeypatch.setattr(loso.data, "load_sequences", lambda dataset, names, data_dir=None: read.extend(names) or load(dataset, names, data_dir))
    monkeypatch.setattr(loso.train, "train", lambda cfg, folder, data_dir=None, resume=False: trained.append(cfg))
    cfg = end_to_end.recipe("tumvi", residual=True, filter_in_loss=False, start_at_prior=True)
    loso.train_folds(cfg, tmp_path, seeds=[0], epochs=7, data_dir=data_dir, split="train")
    assert set(read) == set(train_names)
    fits = {s.name: evaluate.fitted_bias(w, evaluate.raw_gyro(w)) for s in load("tumvi", train_names, data_dir) for w in [evaluate.evaluation_window(s)]}
    for c, fold in zip(trained, fold_list, strict=True):
        assert c.data.train == fold.others and c.data.test == (fold.held_out,)
        np.testing.assert_allclose(c.model.start_bias_rad_s, np.mean([fits[n] for n in fold.others], axis=0), rtol=1e-9)
    assert cfg.model.start_bias_rad_s != trained[0].model.start_bias_rad_s  # the recipe's, fitted on all three, is not used


def test_the_choice_on_held_out_sequences_is_the_lowest_complete_causal_row():
    result = {"aoe": {"raw": {"a": 9.0, "b": 9.0}, "tuned+attitude": {"a": 2.0, "b": 3.0}, "tuned+offline": {"a": 1.0, "b": 1.0},
                      "first_rest": {"a": 0.5, "b": 0.5}},
              "networks": {"lgc_net": {"a": [1.0, 3.0], "b": [3.0, 3.0]}, "lgc_net+online": {"a": [0.1]}}}  # fmt: skip
    # offline forms, rows that could not ship under the dataset's name, a network row missing a fold: not candidates
    assert loso.online_choice(result) == ("tuned+attitude", 2.5)
    result["networks"]["lgc_net"]["b"] = [1.0, 2.0]
    assert loso.online_choice(result) == ("lgc_net", 1.75)
    # Over several recipes' reports (the same estimator rows): the lowest of them all, and which report it is in
    other = dict(result, networks={"lgc_net+attitude": {"a": [1.0], "b": [1.0]}})
    assert loso.held_out_choice({"r1": result, "r2": other}) == ("r2", "lgc_net+attitude", 1.0)
    result["networks"]["lgc_net"]["b"] = [9.0, 9.0]
    assert loso.held_out_choice({"r1": result})[1:] == ("tuned+attitude", 2.5)
    text = loso.held_out_markdown("x", {"r1": result})
    assert "| `tuned+attitude` | - | 2.50 +- 0.71 (2 sequences) |" in text and "`tuned+offline`" not in text
    assert text.rstrip().endswith("Lowest among the online (causal) pipelines: `tuned+attitude`, 2.50.")


def test_a_winning_network_recipe_ships_the_run_of_it_that_the_tails_choose(monkeypatch, tmp_path):
    """``select_shipped --held-out ... --ship``: the recipe is the configuration of a run kept beside the report
    (one fold's: its training sequences, its prior and its seed are not the recipe); among the candidate runs of
    that recipe on the whole training split, the lowest tails in the winning form ships, through
    ``experiments.evaluate --export``. A run of another recipe (other epochs, no prior start) is not a candidate."""
    from types import SimpleNamespace

    from experiments import evaluate as evaluate_cli
    from experiments import select_shipped
    from tests.fixtures_runs import write_run

    base = config.load(config.ExperimentConfig, "experiments/configs/tumvi.yaml")
    recipe = dataclasses.replace(base, model=dataclasses.replace(base.model, zero_output=True, start_bias_rad_s=(1e-3, -2e-3, 3e-3)))
    fold = loso.folds("tumvi", "train")[0]
    report = tmp_path / "loso-train-x.json"
    config.dump(loso.fold_config(recipe, fold, 2, recipe.train.epochs, (4e-3, 5e-3, 6e-3)), report.with_suffix("") / f"{fold.held_out}-seed2" / pretrained.CONFIG)
    assert loso.recipe_of(report) != recipe  # a fold's configuration ...
    imu = np.random.default_rng(0).normal(size=(64, 6)).astype(np.float32)
    weights = runs.Weights(*model.init(base.model, jax.random.PRNGKey(0), imu.mean(0), imu.std(0)))
    other_epochs = dataclasses.replace(recipe, train=dataclasses.replace(recipe.train, epochs=7))
    candidates = {f"seed{k}": dataclasses.replace(recipe, train=dataclasses.replace(recipe.train, seed=k)) for k in range(3)}
    candidates |= {"epochs": other_epochs, "identity_start": dataclasses.replace(base, train=recipe.train)}
    specs = [str(write_run(tmp_path / name, cfg, weights, imu)) for name, cfg in candidates.items()]
    tails = dict(zip(specs, [3.0, 2.0, 2.5, 1.0, 1.5]))
    assert loso.seed_choice(loso.recipe_of(report), {s: runs.read_config(s) for s in specs}, tails) == specs[1]  # ... of seed1's recipe
    exported = []
    monkeypatch.setattr(evaluate_cli, "main", lambda argv: exported.append(argv) or 0)
    scores = {s: {"attitude": aoe, "none": 9.0} for s, aoe in tails.items()}
    args = SimpleNamespace(candidates=specs, dataset="tumvi", data_dir=None)
    assert select_shipped._ship_network(args, scores, str(report), "lgc_net+attitude", "why", tmp_path / "sel.md") == 0
    argv = exported[0]
    assert argv[:7] == ["--run", specs[1], "--bias", "--export", "tumvi", "--default-bias", "attitude"]
    assert argv[argv.index("--out") + 1] == str(tmp_path / "tumvi-shipped") and "chose " + specs[1] in argv[argv.index("--selection") + 1]
    args.candidates = specs[3:]  # no run of the recipe: nothing ships
    assert select_shipped._ship_network(args, scores, str(report), "lgc_net+attitude", "why", tmp_path / "sel.md") == 2 and len(exported) == 1


def test_rescore_scores_again_only_the_rows_named(monkeypatch, data_dir):
    monkeypatch.setattr(loso.evaluate, "aoe_of", lambda methods, window: dict.fromkeys(methods, 9.0))
    earlier = {"dataset": "tumvi", "aoe": {"raw": {"room1": 1.0}, "generic+offline": {"room1": 2.0}},
               "rows": {"raw": "the raw gyro", "generic+offline": "as it was"}}  # fmt: skip
    result = loso.rescore(earlier, "tumvi", ["generic+offline"], data_dir, log=lambda _: None)
    assert result["aoe"]["raw"] == {"room1": 1.0}
    assert result["aoe"]["generic+offline"] == dict.fromkeys(data.split_names("tumvi", "all"), 9.0)
    assert result["rows"]["generic+offline"] == loso.fixed_rows()["generic+offline"][1]
    with pytest.raises(ValueError, match="not a row that fits nothing: tuned\\+online"):
        loso.rescore(earlier, "tumvi", ["tuned+online"], data_dir)


def _fake_training(trained: list):
    """``train.train`` replaced: a finished run directory whose best weights are a random model."""

    def fake_train(cfg, folder, data_dir=None, resume=False):
        trained.append(folder.name)
        folder.mkdir(parents=True)
        config.dump(cfg, folder / runs.CONFIG)
        runs.write_normalisation(folder, np.zeros(6), np.ones(6))
        best = Checkpoints(folder / runs.BEST, keep=1)
        best.save(3, runs.Weights(*model.init(cfg.model, jax.random.PRNGKey(len(trained)), np.zeros(6), np.ones(6))))
        best.close()
        (folder / runs.METRICS).write_text(json.dumps({"epoch": cfg.train.epochs, "val_loss": 1.0}) + "\n")

    return fake_train


def test_kept_runs_outlast_the_runs_folder_and_are_not_trained_again(monkeypatch, tmp_path):
    trained = []
    monkeypatch.setattr(loso.train, "train", _fake_training(trained))
    cfg = config.load(config.ExperimentConfig, "experiments/configs/tumvi.yaml")
    root, keep = tmp_path / "runs", tmp_path / "kept"
    loso.train_folds(cfg, root, seeds=[0], epochs=7, only=["room2", "room5"], keep=keep)
    assert trained == ["room2-seed0", "room5-seed0"]
    room5 = next(f for f in loso.folds("tumvi") if f.held_out == "room5")
    run_cfg, run_weights = runs.load_best_weights(root / "room5-seed0")
    shutil.rmtree(root)  # runs/ lost between sessions: the kept exports remain
    loso.train_folds(cfg, root, seeds=[0, 1], epochs=7, only=["room2", "room5"], keep=keep)
    assert trained[2:] == ["room2-seed1", "room5-seed1"]
    kept_cfg, load_weights = loso._trained(tmp_path / "elsewhere", keep, room5, 0)
    assert kept_cfg == run_cfg
    assert jax.tree.all(jax.tree.map(np.array_equal, load_weights(), run_weights))
    assert loso._trained(tmp_path / "elsewhere", keep, room5, 2) is None
    (root / "room5-seed1" / runs.METRICS).write_text(json.dumps({"epoch": 3, "val_loss": 1.0}) + "\n")  # still training
    assert loso._trained(root, None, room5, 1) is None and loso._trained(root, None, room5, 0) is None
    assert loso._trained(root, None, next(f for f in loso.folds("tumvi") if f.held_out == "room2"), 1) is not None
    (keep / "room2-seed0" / pretrained.WEIGHTS).unlink()  # an export with neither weights nor scores: trained again
    loso.train_folds(cfg, root, seeds=[0], epochs=7, only=["room2"], keep=keep)
    assert trained[-1] == "room2-seed0" and (keep / "room2-seed0" / pretrained.WEIGHTS).is_file()


def test_a_kept_runs_scores_are_stored_and_read_back_while_its_estimator_is_the_same(monkeypatch, tmp_path, data_dir):
    """Scoring a run costs minutes (its prior refit on ten sequences): a kept run's are stored beside it and read
    back, and scored again once the estimator they started from changes."""
    monkeypatch.setattr(loso.train, "train", _fake_training([]))
    cfg = config.load(config.ExperimentConfig, "experiments/configs/tumvi.yaml")
    root, keep = tmp_path / "runs", tmp_path / "kept"
    loso.train_folds(cfg, root, seeds=[0], epochs=7, only=["room2"], keep=keep)
    scored = []

    def fake_score(cfg, weights, start, fold, windows):
        scored.append((fold.held_out, start.prior))
        return {"lgc_net": float(len(scored))}

    monkeypatch.setattr(loso, "_score_network", fake_score)

    def scores():
        return loso.network_scores("tumvi", root, [0], data_dir, log=lambda _: None, keep=keep)["networks"]

    assert scores() == {"lgc_net": {"room2": [1.0]}} and (keep / "room2-seed0" / loso.SCORES).is_file()
    assert scores() == {"lgc_net": {"room2": [1.0]}} and len(scored) == 1  # read back, not scored again
    stored = keep / "room2-seed0" / loso.SCORES  # written before OnlineConfig.rest_gate existed: still the same
    old = json.loads(stored.read_text())
    del old["estimator"]["online"]["rest_gate"]
    stored.write_text(json.dumps(old))
    assert scores() == {"lgc_net": {"room2": [1.0]}} and len(scored) == 1
    changed = dataclasses.replace(bias.dataset_estimator("tumvi"), prior=(1e-3, 0.0, 0.0))
    monkeypatch.setattr(loso.bias, "dataset_estimator", lambda dataset: changed)
    assert scores() == {"lgc_net": {"room2": [2.0]}} and scored[-1] == ("room2", (1e-3, 0.0, 0.0))
    assert scores() == {"lgc_net": {"room2": [2.0]}} and len(scored) == 2
    (keep / "room2-seed0" / pretrained.WEIGHTS).unlink()  # the scores kept without the weights: still read back
    assert scores() == {"lgc_net": {"room2": [2.0]}} and len(scored) == 2


def test_a_process_that_trained_some_folds_scores_them_first_and_reports_in_fold_order(monkeypatch, tmp_path, data_dir):
    """Two ``--only`` processes ending together each score their own runs before the other's (by then stored)."""
    monkeypatch.setattr(loso.train, "train", _fake_training([]))
    cfg = config.load(config.ExperimentConfig, "experiments/configs/tumvi.yaml")
    root, keep = tmp_path / "runs", tmp_path / "kept"
    order = [f.held_out for f in loso.folds("tumvi")]
    mine, theirs = order[-1], order[0]
    loso.train_folds(cfg, root, seeds=[0], epochs=7, only=[mine, theirs], keep=keep)
    scored = []
    monkeypatch.setattr(loso, "_score_network", lambda cfg, weights, start, fold, windows: scored.append(fold.held_out) or {"lgc_net": 1.0})
    result = loso.network_scores("tumvi", root, [0], data_dir, log=lambda _: None, keep=keep, first=[mine])["networks"]
    assert scored == [mine, theirs] and list(result["lgc_net"]) == [theirs, mine]


@pytest.mark.parametrize("dataset", ["euroc", "tumvi"])
def test_the_network_rows_described_are_those_of_the_estimator_that_follows_it(dataset):
    """EuRoC's estimator has no composite form: its report describes no ``lgc_net+composite`` row."""
    cfg = config.load(config.ExperimentConfig, f"experiments/configs/{dataset}.yaml")
    forms = bias.dataset_estimator(dataset).forms
    assert list(loso.network_rows(cfg, dataset)) == ["lgc_net", *(f"lgc_net+{form}" for form in forms)]
    assert ("composite" in forms) == (dataset == "tumvi")


def test_an_earlier_reports_network_rows_give_way_to_the_new_networks():
    """``--rows-from`` an earlier report: its estimator rows kept, its network rows (a TUM-VI-like composite that
    the new EuRoC network has not) and their descriptions replaced."""
    cfg = config.load(config.ExperimentConfig, "experiments/configs/euroc.yaml")
    earlier = {"dataset": "euroc", "aoe": {"raw": {"a": 1.0}}, "rows": {"raw": "the raw gyro", "lgc_net+composite": "old"},
               "networks": {"lgc_net+composite": {"a": [1.0]}}}  # fmt: skip
    result = loso.with_networks(earlier, {"networks": {"lgc_net": {"a": [2.0]}}}, cfg, "euroc")
    assert result["networks"] == {"lgc_net": {"a": [2.0]}} and result["aoe"] == earlier["aoe"]
    assert list(result["rows"]) == ["raw", *loso.network_rows(cfg, "euroc")] and "lgc_net+composite" not in result["rows"]
    debiased = dataclasses.replace(cfg, loss=dataclasses.replace(cfg.loss, debias=True))
    assert all("blind to each window's constant" in what for what in loso.network_rows(debiased, "euroc").values())


def test_the_report_gives_mean_and_spread_over_sequences_and_seeds():
    result = {"dataset": "x", "rows": {"raw": "the raw gyro"},
              "aoe": {"raw": {"a": 1.0, "b": 2.0, "c": 6.0}},
              "networks": {"lgc_net": {"a": [1.0, 3.0], "b": [2.0, 2.0], "c": [4.0, 8.0]}}}  # fmt: skip
    text = loso.markdown(result, "cmd")
    raw = next(line for line in text.splitlines() if line.startswith("| raw |"))
    assert raw.endswith(f"| 3.00 +- {np.std([1, 2, 6], ddof=1):.2f} |")
    net = next(line for line in text.splitlines() if line.startswith("| lgc_net"))
    per_seq = np.array([2.0, 2.0, 6.0])  # the seeds' mean per sequence
    seed_means = np.array([np.mean([1, 2, 4]), np.mean([3, 2, 8])])
    assert "(2 seeds, 3 folds)" in net and "| 2.00 | 2.00 | 6.00 |" in net
    assert net.endswith(f"{per_seq.mean():.2f} +- {per_seq.std(ddof=1):.2f}, seed std of the mean {seed_means.std(ddof=1):.2f} |")
    # While runs are missing: the cells and their mean take every seed kept (a: 1 and 3, b and c: one each)
    result["networks"]["lgc_net"] |= {"b": [2.0], "c": [4.0]}
    net = next(line for line in loso.markdown(result, "cmd").splitlines() if line.startswith("| lgc_net"))
    per_seq = np.array([2.0, 2.0, 4.0])
    assert "(1-2 seeds, 3 folds) | 2.00 | 2.00 | 4.00 |" in net
    assert net.endswith(f"{per_seq.mean():.2f} +- {per_seq.std(ddof=1):.2f} (1 of every fold, 4 runs) |")


def test_first_rest_subtracts_the_mean_of_a_rest_at_the_start(data_dir):
    """V1_01 rests at its start: the bias removed is the mean of a run of whole 0.5-s blocks in its first 3 s."""
    seq = evaluate.evaluation_window(data.load_sequences("euroc", ["V1_01_easy"], data_dir)[0])
    removed = seq.gyro[:-1] - evaluate.first_rest(seq)
    np.testing.assert_allclose(removed, np.broadcast_to(removed[0], removed.shape), atol=1e-12)
    gyro = seq.gyro.astype(np.float64)
    runs = [(b, n) for b in range(6) for n in range(2, 7 - b) if np.allclose(gyro[100 * b : 100 * (b + n)].mean(0), removed[0], atol=1e-12)]
    assert runs, removed[0]
    assert np.abs(removed[0] - gyro[seq.t - seq.t[0] < 2.0].mean(0)).max() < 2e-3  # near the 2-s static mean
    moving = data.load_sequences("tumvi", ["room2"], data_dir)[0]  # never rests: the raw gyro
    np.testing.assert_array_equal(evaluate.first_rest(moving), evaluate.raw_gyro(moving))
