"""lgc_jax: LGC-Net gyroscope calibration in JAX/Flax.

The research API: pure, differentiable functions with shapes in their names (see each one's docstring)::

    import lgc_jax
    lgc_jax.configure(devices=1, x64=True)                 # optional; before JAX computes anything
    rots_Tp1x3x3 = lgc_jax.integrate.integrate(rates_Tx3, dt_T, q0_wxyz)   # R_{n+1} = R_n exp(w_n dt_n)
    omega_Jx3x3 = lgc_jax.block_increments(rates_Tx3, dt_T, 16)            # the loss's 16-sample increments
    loss = lgc_jax.increment_loss(rates_BxTx3, dt_BxT, q_gt_BxTp1x4, valid_BxTp1)
    params, model_state = lgc_jax.init(lgc_jax.ModelConfig("causal"), key, mean_6, std_6)
    w_tilde_BxTx3, _ = lgc_jax.apply(config, params, model_state, imu_BxTx6, train=False)
    cfg, weights, info = lgc_jax.load_pretrained("euroc-faithful")         # or load_run(RUN_DIR)
    streamer = lgc_jax.Streamer(cfg.model, *weights)                        # online, chunk by chunk

Names are imported on first use, so ``import lgc_jax`` is cheap and does not import JAX: ``configure``
(the number of CPU devices, float64) can still run first.
"""

import importlib

__version__ = "0.1.0"

# name -> (module, attribute; None for the module itself)
_EXPORTS = {
    "so3": ("lgc_jax.so3", None),
    "integrate": ("lgc_jax.integrate", None),
    "increments": ("lgc_jax.integrate", "increments"),
    "block_products": ("lgc_jax.integrate", "block_products"),
    "block_increments": ("lgc_jax.integrate", "block_increments"),
    "relative_increments": ("lgc_jax.integrate", "relative_increments"),
    "LossConfig": ("lgc_jax.losses", "LossConfig"),
    "increment_loss": ("lgc_jax.losses", "increment_loss"),
    "ModelConfig": ("lgc_jax.model", "ModelConfig"),
    "init": ("lgc_jax.model", "init"),
    "apply": ("lgc_jax.model", "apply"),
    "receptive_field": ("lgc_jax.model", "receptive_field"),
    "Streamer": ("lgc_jax.stream", "Streamer"),
    "StreamState": ("lgc_jax.stream", "StreamState"),
    "batch_rates": ("lgc_jax.stream", "batch_rates"),
    "load_pretrained": ("lgc_jax.pretrained", "load"),
    "load_run": ("lgc_jax.runs", "load_best_weights"),
    "load_ensemble": ("lgc_jax.ensemble", "load"),
    "BiasEstimator": ("lgc_jax.bias", "BiasEstimator"),
    "OnlineFilter": ("lgc_jax.bias", "OnlineFilter"),
    "read_imu_log": ("lgc_jax.data.imu_log", "read"),
    "configure": ("lgc_jax.runtime", "configure"),
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'lgc_jax' has no attribute {name!r}")
    module, attribute = _EXPORTS[name]
    value = importlib.import_module(module)
    if attribute is not None:
        value = getattr(value, attribute)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__():
    return sorted(set(globals()) | set(_EXPORTS))
