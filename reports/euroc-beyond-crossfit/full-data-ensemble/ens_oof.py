# The 3-seed ensemble of the full-data beyond networks, followed by v7 refit on the out-of-fold 3-seed ensembles
# (each training sequence: the mean of the three fold networks, one per seed, that held it out).
from pathlib import Path

from lgc_jax import runtime

runtime.configure(devices=1, x64=True)
from lgc_jax import crossfit, data, evaluate, tuning

windows = [evaluate.evaluation_window(s) for s in data.load_sequences('euroc', 'train')]
folds = [crossfit.run_dir('runs', 'euroc', 'beyond', f, 3, s) for f in range(3) for s in range(3)]
unseen = crossfit.out_of_fold(folds)
inputs = [unseen(w) for w in windows]
base = tuning.load_estimator('euroc')
oof = tuning.refit_prior(base, crossfit.lookup(windows, inputs), windows)
out = Path('reports/euroc-beyond-crossfit/full-data-ensemble')
tuning.write_estimator(oof, out / 'out_of_fold-estimator.yaml', 'v7 refit on the out-of-fold 3-seed ensembles of the fold networks (this script)')
val = crossfit.held_out_score(oof, windows, inputs)
ens = crossfit.fold_ensemble([f'runs/euroc-beyond-seed{s}' for s in range(3)])  # the mean output of the three runs
inputs_with = {'ensemble_oof': (ens, oof), 'ensemble_in_sample': (ens, tuning.refit_prior(base, ens, windows))}
methods, sources = evaluate.bias_rows(inputs_with)
methods = {m: f for m, f in methods.items() if m != 'oracle_bias'}
seqs = data.load_sequences('euroc', 'test')
table = evaluate.summary(evaluate.evaluate(methods, seqs), 'euroc')
lines = ['# 3-seed ensemble of the full-data `beyond` networks (seeds 0-2), test AOE (deg)', '',
         'validation: held-out AOE over the training sequences of the out-of-fold 3-seed ensembles with the out-of-fold estimator: '
         + ', '.join(f'{f} {v:.3f}' for f, v in val.items()), '',
         '| method | ' + ' | '.join(s.name for s in seqs) + ' | average |', '| --- |' + ' --- |' * (len(seqs) + 1)]
for m in methods:
    lines.append(f'| {m} | ' + ' | '.join(f"{table[m][s.name]['aoe_deg']:.2f}" for s in seqs) + f" | {table[m]['average']['aoe_deg']:.2f} |")
(out / 'results.md').write_text('\n'.join(lines) + '\n')
print("\n".join(lines))
