"""How the shipped settings were chosen: estimator searches, nested and bagged scores, cross-fitting, the
reproduction and ablation reports, the sample-rate study.

The library (everything else in ``lgc_jax``) never imports this package (``tests/test_layers.py``); the
``experiments/`` entry points and ``docs/accuracy.md`` are its users.
"""
