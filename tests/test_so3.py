"""SO(3) maths against scipy's Rotation (float64) and central finite differences."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lgc_jax import so3

N_RANDOM = 10_000


def random_rotvecs(n: int, seed: int = 0) -> np.ndarray:
    """Uniform axes; angles uniform in [0, pi] plus blocks at 0, 1e-8 rad and within 1e-6 of pi."""
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(0.0, np.pi, n)
    angles[: n // 10] = 1e-8
    angles[n // 10 : n // 5] = np.pi - rng.uniform(0.0, 1e-6, n // 10)
    angles[n // 5 : n // 5 + 10] = 0.0
    angles[n // 5 + 10 : n // 5 + 20] = np.pi
    return axes * angles[:, None]


def same_rotvec_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance between rotation vectors, treating phi and -phi as equal when |phi| = pi."""
    d = np.linalg.norm(a - b, axis=-1)
    at_pi = np.abs(np.linalg.norm(b, axis=-1) - np.pi) < 1e-5
    flipped = np.linalg.norm(a + b, axis=-1)
    return np.where(at_pi, np.minimum(d, flipped), d)


@pytest.fixture(scope="module")
def rotvecs64():
    return random_rotvecs(N_RANDOM)


def test_hat_vee_cross(x64):
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(2, 50, 3))
    np.testing.assert_allclose(so3.hat(jnp.array(a)) @ b[..., None], np.cross(a, b)[..., None], atol=1e-12)
    np.testing.assert_allclose(so3.vee(so3.hat(jnp.array(a))), a, atol=0)


def test_exp_log_match_scipy_float64(x64, rotvecs64):
    rots = np.asarray(so3.exp(jnp.array(rotvecs64)))
    np.testing.assert_allclose(rots, Rotation.from_rotvec(rotvecs64).as_matrix(), atol=1e-14)
    logs = np.asarray(so3.log(jnp.array(rots)))
    scipy_logs = Rotation.from_matrix(rots).as_rotvec()
    assert same_rotvec_distance(logs, scipy_logs).max() < 1e-13
    assert same_rotvec_distance(logs, rotvecs64).max() < 1e-13
    angles = np.linalg.norm(logs, axis=-1)
    assert angles.min() >= 0 and angles.max() <= np.pi + 1e-15


def test_quaternions_match_scipy_float64(x64, rotvecs64):
    q_scipy = Rotation.from_rotvec(rotvecs64).as_quat()[:, [3, 0, 1, 2]]  # scipy is (x, y, z, w)
    q_exp = np.asarray(so3.quat_exp_wxyz(jnp.array(rotvecs64)))
    sign = np.sign(np.sum(q_exp * q_scipy, axis=-1, keepdims=True))
    np.testing.assert_allclose(q_exp, sign * q_scipy, atol=1e-15)
    rots = Rotation.from_rotvec(rotvecs64).as_matrix()
    np.testing.assert_allclose(so3.quat_to_matrix_wxyz(jnp.array(q_scipy)), rots, atol=1e-14)
    q_mat = np.asarray(so3.quat_wxyz_from_matrix(jnp.array(rots)))
    assert np.all(q_mat[:, 0] >= 0)
    np.testing.assert_allclose(np.abs(np.sum(q_mat * q_scipy, axis=-1)), 1.0, atol=1e-14)
    # log(q) == log(-q), both equal to the rotation vector.
    for q in (q_scipy, -q_scipy):
        assert same_rotvec_distance(np.asarray(so3.quat_log_wxyz(jnp.array(q))), rotvecs64).max() < 1e-13


def test_group_properties(x64):
    rng = np.random.default_rng(2)
    a, b = (jnp.array(random_rotvecs(500, seed=s)) for s in (3, 4))
    ra, rb = so3.exp(a), so3.exp(b)
    # Orthonormal with determinant +1.
    np.testing.assert_allclose(jnp.swapaxes(ra, -1, -2) @ ra, np.broadcast_to(np.eye(3), ra.shape), atol=1e-14)
    np.testing.assert_allclose(jnp.linalg.det(ra), 1.0, atol=1e-14)
    # exp(-phi) = exp(phi)^T; quaternion product matches the matrix product.
    np.testing.assert_allclose(so3.exp(-a), jnp.swapaxes(ra, -1, -2), atol=1e-14)
    qa, qb = so3.quat_exp_wxyz(a), so3.quat_exp_wxyz(b)
    np.testing.assert_allclose(so3.quat_to_matrix_wxyz(so3.quat_multiply_wxyz(qa, qb)), ra @ rb, atol=1e-14)
    np.testing.assert_allclose(
        so3.quat_multiply_wxyz(qa, so3.quat_conjugate_wxyz(qa)), np.broadcast_to([1.0, 0, 0, 0], qa.shape), atol=1e-15
    )
    # Geodesic angle: matrix and quaternion forms agree with scipy.
    expected = (Rotation.from_rotvec(np.array(a)).inv() * Rotation.from_rotvec(np.array(b))).magnitude()
    np.testing.assert_allclose(so3.geodesic_angle(ra, rb), expected, atol=1e-12)
    np.testing.assert_allclose(so3.geodesic_angle_wxyz(qa, -qb), expected, atol=1e-12)
    scaled = rng.normal(size=(20, 4)) * 3.0
    np.testing.assert_allclose(np.linalg.norm(so3.quat_normalize_wxyz(jnp.array(scaled)), axis=-1), 1.0, atol=1e-15)


# Float32: stated tolerances, measured on the same 10,000 rotations (max abs errors seen: exp 5.2e-7,
# log 6.0e-7 rad, also within 1e-6 of pi, thanks to the quaternion route).
def test_float32_tolerances(rotvecs64):
    phi32 = jnp.array(rotvecs64, jnp.float32)
    rots32 = so3.exp(phi32)
    assert rots32.dtype == jnp.float32
    np.testing.assert_allclose(rots32, Rotation.from_rotvec(rotvecs64).as_matrix(), atol=1e-6)
    logs32 = np.asarray(so3.log(rots32), np.float64)
    assert same_rotvec_distance(logs32, rotvecs64).max() < 2e-6


FUNCTIONS = {
    "exp": lambda v: so3.exp(v),
    "log_of_exp": lambda v: so3.log(so3.exp(v)),
    "quat_exp": lambda v: so3.quat_exp_wxyz(v),
    "quat_log_of_exp": lambda v: so3.quat_log_wxyz(so3.quat_exp_wxyz(v)),
    "quat_from_matrix": lambda v: so3.quat_wxyz_from_matrix(so3.exp(v)),
    "matrix_from_quat": lambda v: so3.quat_to_matrix_wxyz(so3.quat_exp_wxyz(v)),
    # Against a fixed rotation 1 rad away: the norm is smooth there, the small-angle exp(v) is still exercised.
    "geodesic_angle": lambda v: so3.geodesic_angle(so3.exp(v), so3.exp(jnp.array([0.6, -0.8, 0.0], v.dtype))),
}


def central_difference_jacobian(f, x: np.ndarray, h: float = 1e-6) -> np.ndarray:
    cols = []
    for i in range(x.size):
        e = np.zeros_like(x)
        e.flat[i] = h
        cols.append((np.asarray(f(jnp.array(x + e))) - np.asarray(f(jnp.array(x - e)))) / (2 * h))
    return np.stack(cols, axis=-1)


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_jacobians_match_finite_differences(x64, name):
    f = jax.jit(FUNCTIONS[name])  # compiled once: op by op, the 6 differences per angle took seconds
    rng = np.random.default_rng(5)
    # A generic angle, one above the float64 Taylor threshold (1.2e-4 rad) and one below it.
    for angle in (2.0, 1e-3, 1e-5):
        axis = rng.normal(size=3)
        x = axis / np.linalg.norm(axis) * angle
        jac = np.asarray(jax.jacfwd(f)(jnp.array(x)))
        # rtol covers the O(h^2 / angle^2) truncation of the differences at small angles.
        np.testing.assert_allclose(
            jac, central_difference_jacobian(f, x), rtol=1e-5, atol=1e-7, err_msg=f"{name} at {angle}"
        )
        jac_rev = np.asarray(jax.jacrev(f)(jnp.array(x)))
        np.testing.assert_allclose(jac_rev, jac, atol=1e-12)


@pytest.mark.parametrize("dtype", [jnp.float32, jnp.float64])
def test_no_nan_values_or_gradients_at_zero_and_pi(x64, dtype):
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    points = jnp.array([axis * 0.0, axis * 1e-8, axis * (np.pi - 1e-6), axis * np.pi], dtype)
    for name, f in FUNCTIONS.items():
        scalar = lambda v, f=f: jnp.sum(f(v) * jnp.arange(1, f(v).size + 1, dtype=dtype).reshape(f(v).shape))
        values, grads = jax.jit(jax.vmap(lambda p, f=f, scalar=scalar: (f(p), jax.grad(scalar)(p))))(points)
        assert np.isfinite(np.asarray(values)).all() and np.isfinite(np.asarray(grads)).all(), name
    # log directly on matrices at pi (all of its Shepperd branches) and at the identity; and the gradient of exp
    # at 0, which is hat(.) exactly: d exp(v) / dv_i = hat(e_i). One program: op by op these took 8 s.
    @jax.jit
    def matrix_gradients(points):
        rots = so3.exp(points)
        grad_log = jax.vmap(jax.grad(lambda r: jnp.sum(so3.log(r))))(rots)
        grad_angle = jax.vmap(jax.grad(lambda r, rot: so3.geodesic_angle(r, rot)))(rots, rots)
        return grad_log, grad_angle, jax.jacfwd(so3.exp)(jnp.zeros(3, dtype))

    grad_log, grad_angle, jac0 = matrix_gradients(points)
    assert np.isfinite(np.asarray(grad_log)).all() and np.isfinite(np.asarray(grad_angle)).all()
    np.testing.assert_allclose(np.moveaxis(jac0, -1, 0), so3.hat(jnp.eye(3, dtype=dtype)), atol=1e-7)


def test_batch_shapes_and_vmap():
    v = jnp.ones((2, 5, 3)) * 0.1
    assert so3.exp(v).shape == (2, 5, 3, 3)
    assert so3.log(so3.exp(v)).shape == (2, 5, 3)
    assert so3.quat_exp_wxyz(v).shape == (2, 5, 4)
    np.testing.assert_allclose(jax.vmap(so3.exp)(v), so3.exp(v), atol=1e-7)
    np.testing.assert_allclose(jax.jit(so3.log)(so3.exp(v)), v, atol=1e-6)
