"""JAX against the PyTorch original on this CPU, side by side in one run and with the same threads.

Run: ``pip install torch==2.13.0`` (the CPU build), then
``python -m benchmarks.bench_vs_pytorch [--json PATH] [--allocator default|tuned|hugepages]``.

``benchmarks/torch_peer.py`` builds the same network from ``torch.nn`` layers as the original does (Conv1d with
groups, BatchNorm1d, GELU, ReplicationPad1d) and its loss with batched 3x3 products in float64. Our JAX weights
are copied into it and both must give the same eval-mode output to 1e-5 (rad/s) before anything is timed. Then,
with torch using as many threads as JAX's CPU client (all cores):
* a training step on 6 EuRoC windows of 16,000 samples: forward (train mode), loss, backward, Adam update;
* inference on a 30,000-sample sequence (eval mode).
Medians of several runs after warm-up, and the ratios JAX / PyTorch (targets: <= 0.25 and <= 0.33).

Both run in one process, so under the same allocator: ``--allocator default`` (glibc as it is, what the
original code gets; the default here), ``tuned`` or ``hugepages`` (see ``lgc_jax/runtime.py``). Measured on
the 2-core CPU machine with nothing else running (torch 2.13.0+cpu, 2 threads, medians of 7; outputs agree
to 2.4e-7 rad/s), JAX / PyTorch, training step and inference:

    glibc as it is             0.534 s / 1.038 s (0.51)    36.3 ms / 62.5 ms (0.58)
    tuned heap                 0.551 s / 0.701 s (0.79)    20.6 ms / 31.6 ms (0.65)
    transparent huge pages     0.441 s / 0.913 s (0.48)    26.1 ms / 43.9 ms (0.59)
    both                       0.454 s / 0.698 s (0.65)    90 ms   / 30.9 ms (2.9)

PyTorch gains more from the tuned heap than JAX does (its step allocates and frees each activation),
so the like-for-like ratios stay at 0.48-0.79 for the step and 0.58-0.65 for inference: the targets
(0.25 and 0.33) are missed. What the lgc-jax commands get (huge pages for training, the tuned heap for
inference) against the original code with glibc as it is: 0.44 s against 1.04 s (0.42), 20.6 ms against
62.5 ms (0.33). This peer is faster than the ~1.6 s / ~63 ms quoted in issue 7 for "the same network
written with PyTorch's layers" (that code's loss and bookkeeping are not reproduced here, only the
network and a float64 loss). With other jobs on the machine PyTorch slows far more than JAX (seen: 10.6 s
and 676 ms against 2.7 s and 66 ms), so ratios from a loaded machine flatter JAX: quote only quiet runs.
"""

from __future__ import annotations

import os
import time

import jax
import jax.numpy as jnp
import numpy as np

from benchmarks import common

jax.config.update("jax_enable_x64", True)

from lgc_jax import config as config_lib  # noqa: E402
from lgc_jax import data, model, so3, train  # noqa: E402

CONFIGS = __import__("pathlib").Path(__file__).resolve().parents[1] / "experiments" / "configs"


def copy_weights(net, params: dict, model_state: dict) -> None:
    """JAX ``[K, C]`` depthwise and ``[C_in, C_out]`` 1x1 kernels into torch's ``[C, 1, K]`` and ``[C_out, C_in, 1]``."""
    import torch

    def put(tensor, value):
        with torch.no_grad():
            tensor.copy_(torch.as_tensor(np.asarray(value, np.float32)))

    for i, block in enumerate(net.blocks):
        p, s = params["blocks"][f"dsc{i + 1}"], model_state["blocks"][f"dsc{i + 1}"]
        put(block.dw.weight, np.asarray(p["depthwise"]["kernel"]).T[:, None, :])
        put(block.pw.weight, np.asarray(p["pointwise"]["kernel"]).T[:, :, None])
        for bn, name in ((block.bn1, "norm_depthwise"), (block.bn2, "norm_pointwise")):
            put(bn.weight, p[name]["scale"])
            put(bn.bias, p[name]["bias"])
            put(bn.running_mean, s[name]["mean"])
            put(bn.running_var, s[name]["var"])
    lka = params["lka"]
    for conv, name in ((net.lka.dw, "depthwise"), (net.lka.dwd, "depthwise_dilated")):
        put(conv.weight, np.asarray(lka[name]["kernel"]).T[:, None, :])
        put(conv.bias, lka[name]["bias"])
    put(net.lka.pw.weight, np.asarray(lka["pointwise"]["kernel"]).T[:, :, None])
    put(net.lka.pw.bias, lka["pointwise"]["bias"])
    put(net.out.weight, np.asarray(params["out"]["kernel"]).T[:, :, None])
    put(net.out.bias, params["out"]["bias"])
    put(net.C, params["C"])


def main() -> None:
    args = common.parse(common.parser(__doc__.splitlines()[0]), allocator="default")
    import torch

    from benchmarks.torch_peer import TorchLGCNet, torch_loss

    threads = os.cpu_count()
    torch.set_num_threads(threads)
    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / "euroc.yaml")
    seqs = data.load_sequences("euroc", "train")
    mean, std = data.normalisation(seqs)
    state = train.init_state(cfg, mean, std)
    net = TorchLGCNet(mean, std, np.radians(cfg.model.gyro_std_deg), cfg.model.dropout)
    copy_weights(net, state.params, state.model_state)

    # 1. Same network: eval-mode outputs on a real 30,000-sample sequence.
    test = data.load_sequences("euroc", ["MH_02_easy"])[0]
    imu = test.imu[None, :30_000]
    jax_infer = jax.jit(lambda p, s, x: model.apply(cfg.model, p, s, x, train=False)[0])
    net.eval()
    with torch.no_grad():
        out_torch = net(torch.as_tensor(imu)).numpy()
    out_jax = np.asarray(jax_infer(state.params, state.model_state, jnp.asarray(imu)))
    max_abs_diff = float(np.abs(out_jax - out_torch).max())
    assert max_abs_diff < 1e-5, f"JAX and PyTorch disagree by {max_abs_diff} rad/s"

    # 2. Inference, 30,000 samples.
    imu_jax, imu_torch = jnp.asarray(imu), torch.as_tensor(imu)
    jax_inf = common.time_call(lambda: jax_infer(state.params, state.model_state, imu_jax), repeats=args.repeats)

    def torch_infer():
        with torch.no_grad():
            return net(imu_torch)

    torch_inf = common.time_call(torch_infer, repeats=args.repeats)

    # 3. Training step, 6 x 16,000.
    batch = data.sample_train_batch(data.train_source(seqs), jax.random.PRNGKey(0))
    step = jax.jit(train.train_step, static_argnums=0, donate_argnums=1)
    key = jax.random.PRNGKey(1)
    holder = {"state": state}

    def jax_step():
        holder["state"], metrics = step(cfg, holder["state"], batch, key)
        return metrics

    compile_start = time.perf_counter()
    common.block(jax_step())
    jax_compile = time.perf_counter() - compile_start
    jax_train = common.time_call(jax_step, repeats=args.repeats)

    net.train()
    opt = torch.optim.Adam(net.parameters(), lr=cfg.optim.lr, weight_decay=cfg.optim.weight_decay)
    imu_b = torch.as_tensor(np.asarray(batch.imu))
    dt_b = torch.as_tensor(np.asarray(batch.dt))
    rots_gt = torch.as_tensor(np.asarray(so3.quat_to_matrix_wxyz(batch.q_gt_wxyz.astype(jnp.float64))))

    def torch_step():
        opt.zero_grad()
        loss = torch_loss(net(imu_b), dt_b, rots_gt, cfg.loss.skip_blocks)
        loss.backward()
        opt.step()
        return loss.detach()

    torch_train = common.time_call(torch_step, repeats=args.repeats)
    common.report(
        {
            "threads": threads,
            "max_abs_diff": max_abs_diff,
            "jax_inference_s": jax_inf["median_s"],
            "torch_inference_s": torch_inf["median_s"],
            "inference_ratio": jax_inf["median_s"] / torch_inf["median_s"],
            "jax_train_step_s": jax_train["median_s"],
            "torch_train_step_s": torch_train["median_s"],
            "train_step_ratio": jax_train["median_s"] / torch_train["median_s"],
            "jax_train_compile_s": jax_compile,
            "torch_version": torch.__version__,
            "peak_rss_mib": common.peak_rss_mib(),
            "allocator": args.allocator,
        },
        args.json,
    )


if __name__ == "__main__":
    main()
