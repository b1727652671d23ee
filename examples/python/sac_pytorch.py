#!/usr/bin/env python3
"""Soft actor-critic (Haarnoja et al. 2018, with the automatic temperature of Haarnoja et al.
2019) in PyTorch, training on ssmc.Env and writing its front with ssmc's front writer, so the
result goes into `ssmc pareto compare` beside the C++ agents (docs/python.md).

One agent per weight tau_1 of Eq. 19: the reward is tau_1 r1 + (1 - tau_1) r2. Each trained agent
is played deterministically (the mean action) on the fixed evaluation seeds of docs/drl.md through
the C++ episode loop, and its episodes become one front row (ssmc.played_front_point), as the C++
agents' rows are made.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/sac_pytorch.py \
        --steps 20000 --weights 0.3,0.5,0.7 --out sac-py/
    build/release/experiments/ssmc pareto compare sac-py/front.csv other/front.csv
"""
import argparse
import copy
import os
import time

import numpy as np
import torch
from torch import nn

import ssmc

EVALUATION_SEED_BASE = 20250101  # docs/drl.md: derive_seed(base, "evaluation", k)


def mlp(inputs: int, outputs: int, width: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(inputs, width), nn.ReLU(), nn.Linear(width, width), nn.ReLU(),
                         nn.Linear(width, outputs))


class Actor(nn.Module):
    """Tanh-squashed Gaussian policy."""

    def __init__(self, observations: int, actions: int, width: int):
        super().__init__()
        self.body = mlp(observations, 2 * actions, width)

    def forward(self, obs: torch.Tensor):
        mean, log_std = self.body(obs).chunk(2, dim=-1)
        log_std = log_std.clamp(-20.0, 2.0)
        noise = torch.randn_like(mean)
        pre_tanh = mean + log_std.exp() * noise
        action = torch.tanh(pre_tanh)
        # log N(pre_tanh; mean, std) minus the log-determinant of tanh (Haarnoja 2018, App. C).
        log_prob = (-0.5 * noise.pow(2) - log_std - 0.5 * np.log(2 * np.pi)).sum(-1)
        log_prob -= (2 * (np.log(2) - pre_tanh - nn.functional.softplus(-2 * pre_tanh))).sum(-1)
        return action, log_prob, torch.tanh(mean)


class Sac:
    def __init__(self, observations, actions, args):
        self.actor = Actor(observations, actions, args.hidden)
        self.critics = nn.ModuleList([mlp(observations + actions, 1, args.hidden)
                                      for _ in range(2)])
        self.targets = copy.deepcopy(self.critics)
        self.log_alpha = torch.zeros(1, requires_grad=True)
        self.target_entropy = -float(actions)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=args.lr)
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=args.lr)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=args.lr)
        self.gamma, self.tau = args.gamma, args.soft_update

    def q(self, nets, obs, act):
        x = torch.cat([obs, act], dim=-1)
        return torch.min(nets[0](x), nets[1](x)).squeeze(-1)

    def update(self, obs, act, rew, nxt, bootstrap):
        alpha = self.log_alpha.exp().detach()
        with torch.no_grad():
            next_act, next_logp, _ = self.actor(nxt)
            target = rew + self.gamma * bootstrap * (self.q(self.targets, nxt, next_act)
                                                     - alpha * next_logp)
        x = torch.cat([obs, act], dim=-1)
        critic_loss = sum(((c(x).squeeze(-1) - target) ** 2).mean() for c in self.critics)
        self.critic_opt.zero_grad()
        critic_loss.backward()
        self.critic_opt.step()

        new_act, logp, _ = self.actor(obs)
        actor_loss = (alpha * logp - self.q(self.critics, obs, new_act)).mean()
        self.actor_opt.zero_grad()
        actor_loss.backward()
        self.actor_opt.step()

        alpha_loss = -(self.log_alpha * (logp.detach() + self.target_entropy)).mean()
        self.alpha_opt.zero_grad()
        alpha_loss.backward()
        self.alpha_opt.step()

        with torch.no_grad():
            for target_p, p in zip(self.targets.parameters(), self.critics.parameters()):
                target_p.mul_(1 - self.tau).add_(self.tau * p)

    def act(self, obs: np.ndarray, deterministic: bool) -> np.ndarray:
        with torch.no_grad():
            action, _, mean = self.actor(torch.as_tensor(obs, dtype=torch.float32))
        return (mean if deterministic else action).numpy().astype(np.float64)


def train(weight: float, args, scenario) -> Sac:
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    env = ssmc.Env(scenario, reward_weights=(weight, 1.0 - weight))
    n_obs, n_act = env.observation_size, env.action_size
    agent = Sac(n_obs, n_act, args)
    capacity = min(args.steps, 1_000_000)
    buf = {"obs": np.zeros((capacity, n_obs), np.float32), "act": np.zeros((capacity, n_act),
           np.float32), "rew": np.zeros(capacity, np.float32), "nxt": np.zeros((capacity, n_obs),
           np.float32), "boot": np.zeros(capacity, np.float32)}
    obs, _ = env.reset(seed=ssmc.derive_seed(args.seed, "python-sac-training"))
    for step in range(args.steps):
        if step < args.start_steps:
            action = rng.uniform(-1.0, 1.0, n_act)
        else:
            action = agent.act(obs, deterministic=False)
        action = env.keep_in_region(action)  # as the C++ agents do by default (docs/drl.md)
        nxt, reward, terminated, truncated, _ = env.step(action)
        k = step % capacity
        buf["obs"][k], buf["act"][k], buf["rew"][k], buf["nxt"][k] = obs, action, reward, nxt
        buf["boot"][k] = 0.0 if terminated else 1.0  # a time limit bootstraps (docs/environment.md)
        obs = nxt
        if terminated or truncated:
            obs, _ = env.reset()
        if step >= args.start_steps:
            index = rng.integers(0, min(step + 1, capacity), args.batch)
            agent.update(*(torch.as_tensor(buf[key][index]) for key in
                           ("obs", "act", "rew", "nxt", "boot")))
    return agent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", help="scenario file (default: embedded defaults)")
    parser.add_argument("--steps", type=int, default=20000, help="environment steps per weight")
    parser.add_argument("--start-steps", type=int, default=1000, help="uniform random steps first")
    parser.add_argument("--weights", default="0.5", help="tau_1 values, comma separated")
    parser.add_argument("--evaluation-episodes", type=int, default=10)
    parser.add_argument("--hidden", type=int, default=256)
    parser.add_argument("--batch", type=int, default=256)
    parser.add_argument("--lr", type=float, default=3e-4)
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--soft-update", type=float, default=0.005)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--label", default="python-sac", help="solver column of the front")
    parser.add_argument("--out", required=True, help="folder for front.csv")
    args = parser.parse_args()
    torch.set_num_threads(1)
    scenario = ssmc.Scenario(args.scenario)
    seeds = [ssmc.derive_seed(EVALUATION_SEED_BASE, "evaluation", k)
             for k in range(args.evaluation_episodes)]
    rows = []
    for weight in (float(w) for w in args.weights.split(",")):
        start = time.perf_counter()
        agent = train(weight, args, scenario)
        episodes = [ssmc.play_episode(scenario, lambda o: agent.act(o, deterministic=True), s,
                                      name=args.label, keep_in_region=True) for s in seeds]
        row = ssmc.played_front_point(episodes, scenario, args.label, args.seed, weight)
        rows.append(row)
        print(f"tau_1 = {weight}: f1 = {row.objectives[0]:.4f} bit/s/Hz, f2 = "
              f"{row.objectives[1]:.2f} J/slot, {'feasible' if row.feasible else 'INFEASIBLE'} "
              f"({args.steps} steps, {time.perf_counter() - start:.1f} s)")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "front.csv")
    ssmc.write_front(path, rows)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
