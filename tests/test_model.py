"""The LGC-Net model of SPEC.md section 2: sizes, causality, BatchNorm / dropout semantics, fast kernels.

Shapes are small and the jitted functions are shared by the module (each compilation costs seconds).
"""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from jax import lax

from lgc_jax import model

B, T = 2, 300  # with the 510 samples of padding, the first depthwise gradient spans a chunk + a remainder
EUROC_MEAN = np.array([0.01734, 0.02799, 0.07248, 9.2166, -0.004154, -3.2857], np.float32)
EUROC_STD = np.array([0.3047, 0.2667, 0.2077, 1.3101, 0.6130, 0.9021], np.float32)
FAITHFUL = model.ModelConfig()

apply_jit = jax.jit(model.apply, static_argnums=0, static_argnames="train")


def imu(key, t=T, b=B):
    """Plausible raw [gyro, acc] (float32)."""
    return jnp.asarray(EUROC_MEAN + EUROC_STD * np.asarray(jax.random.normal(key, (b, t, 6))), jnp.float32)


@pytest.fixture(scope="module")
def faithful():
    params, state = model.init(FAITHFUL, jax.random.key(0), EUROC_MEAN, EUROC_STD)
    return params, state


@pytest.fixture(scope="module")
def x_BxTx6():
    return imu(jax.random.key(1))


# --- sizes ---------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "variant, count", [("faithful", 31_090), ("causal", 31_090), ("no_lka", 31_090 - 18_304), ("calibration", 12)]
)
def test_parameter_counts(variant, count):
    params, _ = model.init(model.ModelConfig(variant=variant), jax.random.key(0), EUROC_MEAN, EUROC_STD)
    assert model.param_count(params) == count


def test_parameter_breakdown_matches_spec(faithful):
    params, state = faithful
    blocks = [model.param_count(params["blocks"][f"dsc{i}"]) for i in range(1, 5)]
    assert blocks == [182, 720, 2_464, 9_024]
    assert model.param_count(params["lka"]) == 18_304
    assert model.param_count(params["out"]) == 387
    assert params["C"].shape == (3, 3)
    # Non-trainable: 2 x (6+16 + 16+32 + 32+64 + 64+128) BatchNorm statistics and the 12 input factors.
    assert model.param_count(state) == 2 * 358 + 12
    np.testing.assert_array_equal(state["imu_mean"], EUROC_MEAN)
    np.testing.assert_array_equal(state["imu_std"], EUROC_STD)


def test_state_is_plain_float32_dicts(faithful):
    params, state = faithful

    def check(tree):
        assert type(tree) is dict and all(isinstance(k, str) for k in tree)
        for v in tree.values():
            check(v) if isinstance(v, dict) else None
        assert all(v.dtype == jnp.float32 for v in jax.tree.leaves(tree))

    check(params)
    check(state)


# --- shapes and causality ------------------------------------------------------------------------------------


def test_output_has_the_input_length(faithful, x_BxTx6):
    w, state = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=False)
    assert w.shape == (B, T, 3) and w.dtype == jnp.float32
    assert bool(jnp.all(jnp.isfinite(w)))


def test_faithful_output_sees_exactly_lookahead_future_samples(faithful, x_BxTx6):
    n = 150
    ref, _ = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=False)
    later = x_BxTx6.at[:, n + model.LOOKAHEAD + 1 :].set(imu(jax.random.key(2))[:, n + model.LOOKAHEAD + 1 :])
    out, _ = apply_jit(FAITHFUL, *faithful, later, train=False)
    np.testing.assert_array_equal(out[:, : n + 1], ref[:, : n + 1])
    assert not np.allclose(out[:, n + 1 :], ref[:, n + 1 :])
    # ... and the bound is tight: sample n + 11 reaches output n. Through one chain of kernel taps its
    # effect is below float32 resolution in an untrained network, so look at the exact zero pattern
    # of the gradient instead.
    grad = jax.jit(jax.grad(lambda x: jnp.sum(model.apply(FAITHFUL, *faithful, x, train=False)[0][:, n])))
    g = np.abs(np.asarray(grad(x_BxTx6))).max(axis=(0, 2))
    assert g[n + model.LOOKAHEAD] > 0 and np.all(g[n + model.LOOKAHEAD + 1 :] == 0)
    assert model.receptive_field(FAITHFUL) == (model.RECEPTIVE_PAST + model.LOOKAHEAD, model.LOOKAHEAD)


@pytest.mark.parametrize("variant", ["causal", "no_lka"])
def test_causal_variants_never_see_later_inputs(variant, x_BxTx6):
    cfg = model.ModelConfig(variant=variant)
    params, state = model.init(cfg, jax.random.key(0), EUROC_MEAN, EUROC_STD)
    ref, _ = apply_jit(cfg, params, state, x_BxTx6, train=False)
    for n in (0, 150, T - 2):
        out, _ = apply_jit(cfg, params, state, x_BxTx6.at[:, n + 1 :].add(1.0), train=False)
        np.testing.assert_array_equal(out[:, : n + 1], ref[:, : n + 1])
        assert np.all(np.abs(out[:, n + 1] - ref[:, n + 1]) > 0)
    assert model.receptive_field(cfg)[1] == 0


def test_calibration_variant_is_affine(x_BxTx6):
    cfg = model.ModelConfig(variant="calibration")
    params, state = model.init(cfg, jax.random.key(0), EUROC_MEAN, EUROC_STD)
    assert state == {} and np.all(params["b"] == 0) and float(np.std(params["C"])) > 0
    params = dict(params, b=jnp.array([1e-3, -2e-3, 3e-3]))
    w, _ = model.apply(cfg, params, state, x_BxTx6, train=True)  # no rng needed: nothing random
    expected = x_BxTx6[..., :3] @ (np.eye(3) + params["C"]).T + params["b"]
    np.testing.assert_allclose(w, expected, rtol=1e-6, atol=1e-7)


def test_zero_output_starts_as_the_identity(faithful, x_BxTx6):
    cfg = model.ModelConfig(zero_output=True, c_init_std=0.0)
    params, state = model.init(cfg, jax.random.key(0), EUROC_MEAN, EUROC_STD)
    w, _ = apply_jit(cfg, params, state, x_BxTx6, train=False)
    np.testing.assert_array_equal(w, x_BxTx6[..., :3])
    # the layers before the output are drawn as the default network's, from the same key
    default = {k: v for k, v in faithful[0].items() if k not in ("out", "C")}
    jax.tree.map(np.testing.assert_array_equal, default, {k: params[k] for k in default})
    assert not np.any(params["out"]["kernel"]) and not np.any(params["out"]["bias"])
    # start_bias_rad_s: the untrained network takes that bias out, and only with zero_output
    start = model.ModelConfig(zero_output=True, c_init_std=0.0, start_bias_rad_s=(-0.002, 0.02, 0.078))
    params, state = model.init(start, jax.random.key(0), EUROC_MEAN, EUROC_STD)
    w, _ = apply_jit(start, params, state, x_BxTx6, train=False)
    np.testing.assert_allclose(w, x_BxTx6[..., :3] - np.array([-0.002, 0.02, 0.078]), rtol=0, atol=1e-6)
    with pytest.raises(ValueError, match="start_bias_rad_s"):
        model.ModelConfig(start_bias_rad_s=(0.0, 0.0, 0.078))


# --- train / eval semantics ----------------------------------------------------------------------------------


def test_eval_is_deterministic_and_keeps_the_state(faithful, x_BxTx6):
    a, state_a = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=False)
    b, state_b = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=False)
    np.testing.assert_array_equal(a, b)
    jax.tree.map(np.testing.assert_array_equal, state_a, faithful[1])


def test_train_mode_uses_dropout(faithful, x_BxTx6):
    a, _ = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=True, rng=jax.random.key(1))
    b, _ = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=True, rng=jax.random.key(2))
    again, _ = apply_jit(FAITHFUL, *faithful, x_BxTx6, train=True, rng=jax.random.key(1))
    np.testing.assert_array_equal(a, again)
    assert not np.allclose(a, b)
    with pytest.raises(ValueError, match="rng"):
        model.apply(FAITHFUL, *faithful, x_BxTx6, train=True)


def test_dropout_rate_and_scale():
    x = jnp.ones((4, 1000, 128), jnp.float32)
    y = np.asarray(model.dropout(jax.random.key(0), x, 0.1))
    assert set(np.unique(y)) == {0.0, np.float32(1 / 0.9)}
    assert abs((y == 0).mean() - 0.1) < 3e-3
    # Masks of different keys and of neighbouring elements are independent.
    z = np.asarray(model.dropout(jax.random.PRNGKey(1), x, 0.1)) == 0
    assert abs(((y == 0) & z).mean() - 0.01) < 1e-3
    flat = (y == 0).ravel()
    assert abs((flat[1:] & flat[:-1]).mean() - 0.01) < 1e-3


def test_batchnorm_running_statistics_move_with_weight_0p1(faithful, x_BxTx6):
    """PyTorch semantics: the running variance takes the unbiased batch variance (n / (n - 1)); the
    normalisation itself uses the biased one (checked in test_batchnorm_gelu_vjp_and_values)."""
    params, state = faithful
    _, new_state = apply_jit(FAITHFUL, params, state, x_BxTx6, train=True, rng=jax.random.key(3))
    # The first BatchNorm sees the depthwise convolution of the padded, normalised input.
    x = (np.asarray(x_BxTx6, np.float64) - EUROC_MEAN) / EUROC_STD
    x = np.concatenate([np.repeat(x[:, :1], model.RECEPTIVE_PAST, axis=1), x], axis=1)
    w = np.asarray(params["blocks"]["dsc1"]["depthwise"]["kernel"], np.float64)
    z = sum(x[:, j : j + x.shape[1] - 6] * w[j] for j in range(7))
    mean, var = z.mean(axis=(0, 1)), z.var(axis=(0, 1), ddof=1)
    got = new_state["blocks"]["dsc1"]["norm_depthwise"]
    np.testing.assert_allclose(got["mean"], 0.9 * 0.0 + 0.1 * mean, rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(got["var"], 0.9 * 1.0 + 0.1 * var, rtol=1e-4)
    # Every BatchNorm moved; the input factors did not.
    for name, block in new_state["blocks"].items():
        for norm in ("norm_depthwise", "norm_pointwise"):
            assert not np.allclose(block[norm]["var"], state["blocks"][name][norm]["var"])
    np.testing.assert_array_equal(new_state["imu_std"], state["imu_std"])


# --- kernels against plain formulations ----------------------------------------------------------------------


def grouped_conv(x_BxTxC, w_KxC, dilation):
    """The reference: lax.conv_general_dilated with one group per channel."""
    return lax.conv_general_dilated(
        x_BxTxC,
        w_KxC[:, None, :],
        window_strides=(1,),
        padding="VALID",
        rhs_dilation=(dilation,),
        dimension_numbers=("NWC", "WIO", "NWC"),
        feature_group_count=x_BxTxC.shape[-1],
    )


@pytest.mark.parametrize("k, dilation, t", [(7, 1, 1300), (7, 16, 700), (5, 1, 40), (7, 3, 1100)])
def test_fast_depthwise_equals_grouped_conv(k, dilation, t):
    kx, kw, kg = jax.random.split(jax.random.key(k * dilation), 3)
    x = jax.random.normal(kx, (2, t, 5), jnp.float32)
    w = jax.random.normal(kw, (k, 5), jnp.float32) / math.sqrt(k)
    fast, fast_vjp = jax.vjp(lambda x, w: model.depthwise_conv(x, w, dilation), x, w)
    ref, ref_vjp = jax.vjp(lambda x, w: grouped_conv(x, w, dilation), x, w)
    np.testing.assert_allclose(fast, ref, atol=1e-5)
    g = jax.random.normal(kg, fast.shape, jnp.float32)
    for got, want in zip(fast_vjp(g), ref_vjp(g)):
        np.testing.assert_allclose(got, want, atol=1e-5 * max(1.0, float(jnp.max(jnp.abs(want)))))


@pytest.mark.parametrize("k, dilation, left, right", [(5, 1, 2, 2), (7, 3, 9, 9), (7, 3, 18, 0)])
def test_padded_depthwise_equals_padding_first(k, dilation, left, right):
    """The LKA's zero-padded depthwise (no padded copy kept for the backward pass) against pad + valid."""
    kx, kw, kg = jax.random.split(jax.random.key(k + left), 3)
    x = jax.random.normal(kx, (2, 1100, 5), jnp.float32)  # 2 chunks of the kernel-gradient loop + a remainder
    w = jax.random.normal(kw, (k, 5), jnp.float32) / math.sqrt(k)
    fast, fast_vjp = jax.vjp(lambda x, w: model.depthwise_conv_padded(x, w, dilation, left, right), x, w)
    padded_first = lambda x, w: model.depthwise_conv(model.zero_pad_time(x, left, right), w, dilation)
    plain, plain_vjp = jax.vjp(padded_first, x, w)
    np.testing.assert_array_equal(fast, plain)  # the same sums in the same order
    g = jax.random.normal(kg, fast.shape, jnp.float32)
    for got, want in zip(fast_vjp(g), plain_vjp(g)):  # the kernel gradient sums in another order
        np.testing.assert_allclose(got, want, rtol=1e-6, atol=1e-6 * float(jnp.max(jnp.abs(want))))


def test_bfloat16_precision_tracks_float32(faithful, x_BxTx6):
    """precision="bfloat16" against the float32 model with the same weights.

    bfloat16 keeps 8 significant bits (relative rounding <= 2^-9 = 0.2 %); the network output ``delta`` passes
    5 rounded products (operands and kernels), so it may differ by a few percent of its own size, and the
    gradients, whose cotangents enter the products rounded too, by ~5 % of their size (measured: well under
    1 % and 1-4 % per weight; the tolerances leave a factor ~3). Everything else is float32.
    """
    params, state = faithful
    bf16 = model.ModelConfig(precision="bfloat16")
    gyro = x_BxTx6[..., :3]
    calibrated = gyro + gyro @ params["C"].T
    want = apply_jit(FAITHFUL, params, state, x_BxTx6, train=False)[0]
    got = apply_jit(bf16, params, state, x_BxTx6, train=False)[0]
    delta = float(jnp.max(jnp.abs(want - calibrated)))
    np.testing.assert_allclose(got, want, atol=0.03 * delta)

    def grads(cfg):
        def loss(p):
            w, _ = model.apply(cfg, p, state, x_BxTx6, train=True, rng=jax.random.key(2))
            return jnp.sum(jnp.sin(10.0 * w))

        return jax.jit(jax.grad(loss))(params)

    for g_bf16, g_f32 in zip(jax.tree.leaves(grads(bf16)), jax.tree.leaves(grads(FAITHFUL))):
        assert g_bf16.dtype == jnp.float32
        assert float(jnp.linalg.norm(g_bf16 - g_f32)) <= 0.12 * float(jnp.linalg.norm(g_f32))


def test_precision_is_checked():
    with pytest.raises(ValueError, match="precision"):
        model.ModelConfig(precision="float16")


def test_materialise_is_the_identity():
    x = jnp.array([[jnp.nan, 1.0, -0.0], [jnp.inf, 2.0, 3.0]])
    for v in (x, x[::-1]):  # the first element NaN or not
        np.testing.assert_array_equal(jax.jit(lambda v: model.materialise(model.gelu, v))(v), model.gelu(v))


def test_batchnorm_gelu_vjp_and_values():
    z = 3.0 + 2.0 * jax.random.normal(jax.random.key(0), (3, 50, 4), jnp.float32)
    scale = jnp.array([1.0, 0.5, 2.0, -1.0])
    bias = jnp.array([0.0, 0.1, -0.2, 0.3])

    def reference(z, scale, bias):
        mean = jnp.mean(z, axis=(0, 1))
        var = jnp.var(z, axis=(0, 1))  # biased, as PyTorch's training-mode normalisation
        y = (z - mean) / jnp.sqrt(var + 1e-5) * scale + bias
        return jax.nn.gelu(y, approximate=False), mean, var

    def scalar(fn):
        return lambda *args: (lambda a, m, v: jnp.sum(jnp.sin(a)) + jnp.sum(m**2) + jnp.sum(jnp.cos(v)))(*fn(*args))

    for got, want in zip(model.batchnorm_gelu_train(z, scale, bias), reference(z, scale, bias)):
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-6)
    got = jax.grad(scalar(model.batchnorm_gelu_train), argnums=(0, 1, 2))(z, scale, bias)
    want = jax.grad(scalar(reference), argnums=(0, 1, 2))(z, scale, bias)
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=1e-4, atol=1e-5)


def test_pointwise_vjp():
    # float32 stated: an earlier test may have left x64 on, which would make the defaults float64.
    x = jax.random.normal(jax.random.key(0), (2, 30, 6), jnp.float32)
    w = jax.random.normal(jax.random.key(1), (6, 4), jnp.float32)
    g = jax.random.normal(jax.random.key(2), (2, 30, 4), jnp.float32)
    got = jax.vjp(model.pointwise_conv, x, w)[1](g)
    want = jax.vjp(lambda x, w: jnp.einsum("btc,co->bto", x, w), x, w)[1](g)
    for a, b in zip(got, want):
        np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-5)
    # bfloat16 activations: bfloat16 input gradient, float32 kernel gradient, both near the float32 ones.
    dx, dw = jax.vjp(model.pointwise_conv, x.astype(jnp.bfloat16), w)[1](g)
    assert (dx.dtype, dw.dtype) == (jnp.bfloat16, jnp.float32)
    for a, b in zip((dx, dw), want):
        np.testing.assert_allclose(np.asarray(a, np.float32), b, rtol=2e-2, atol=2e-2 * float(jnp.max(jnp.abs(b))))


# --- initialisation ------------------------------------------------------------------------------------------


def test_initialisation_follows_pytorch(faithful):
    params, state = faithful
    flat = {"/".join(k.key for k in path): np.asarray(v) for path, v in jax.tree_util.tree_leaves_with_path(params)}
    scaled = []  # every conv weight and bias divided by its bound: together they should be U(-1, 1)
    for name, v in flat.items():
        if name.endswith("kernel") or (name.endswith("bias") and "norm" not in name):
            # depthwise kernel [K, C]: fan_in = K; 1x1 kernel [C_in, C_out]: fan_in = C_in.
            fan_in = flat[name.rsplit("/", 1)[0] + "/kernel"].shape[0]
            scaled.append(v.ravel() * math.sqrt(fan_in))
    u = np.concatenate(scaled)
    assert u.size == 31_090 - 9 - 2 * 358 and np.abs(u).max() <= 1.0
    assert abs(np.abs(u).mean() - 0.5) < 0.01 and abs(u.mean()) < 0.02
    for block in params["blocks"].values():
        for norm in ("norm_depthwise", "norm_pointwise"):
            np.testing.assert_array_equal(block[norm]["scale"], 1.0)
            np.testing.assert_array_equal(block[norm]["bias"], 0.0)
    for block in state["blocks"].values():
        for norm in ("norm_depthwise", "norm_pointwise"):
            np.testing.assert_array_equal(block[norm]["mean"], 0.0)
            np.testing.assert_array_equal(block[norm]["var"], 1.0)
    c = np.asarray(params["C"])
    assert 0.01 < c.std() < 0.12 and np.abs(c).max() < 0.3  # 0.05 N(0, 1), 9 draws


def test_init_is_float32_under_x64(x64, x_BxTx6):
    params, state = model.init(FAITHFUL, jax.random.PRNGKey(0), EUROC_MEAN.astype(np.float64), EUROC_STD)
    assert all(v.dtype == jnp.float32 for v in jax.tree.leaves((params, state)))
    w, _ = apply_jit(FAITHFUL, params, state, np.asarray(x_BxTx6, np.float64), train=False)
    assert w.dtype == jnp.float32


# --- differentiation -----------------------------------------------------------------------------------------


def test_training_gradients_are_finite_under_jit(faithful, x_BxTx6):
    params, state = faithful

    def loss(params):
        w, new_state = model.apply(FAITHFUL, params, state, x_BxTx6, train=True, rng=jax.random.key(0))
        return jnp.mean(jnp.square(w - x_BxTx6[..., :3])), new_state

    (value, _), grads = jax.jit(jax.value_and_grad(loss, has_aux=True))(params)
    assert np.isfinite(value)
    assert jax.tree.structure(grads) == jax.tree.structure(params)
    leaves = jax.tree.leaves(grads)
    assert all(bool(jnp.all(jnp.isfinite(g))) for g in leaves)
    assert all(float(jnp.max(jnp.abs(g))) > 0 for g in leaves)
