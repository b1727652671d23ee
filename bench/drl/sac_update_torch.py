#!/usr/bin/env python3
"""The SAC and TransSAC gradient step of ssmc (solvers/drl/src/sac.cpp), written again in PyTorch.

A faithful copy of the update, for measuring ssmc's C++ step against the same step in PyTorch
(bench/drl/compare_pytorch.py runs both in one go). Same networks, sizes and operations:

* actor: MLP (2 x 128, ReLU) giving mean and log sigma (clamped to [-20, 2]) of a tanh-Gaussian;
  the reparameterised log-probability written as in tanh_gaussian.cpp;
* twin soft Q networks as one ensemble (baddbmm over a [2, in, out] weight per layer), V and its
  soft-updated target V-hat, every critic with one output per objective (M = 2);
* policy loss  alpha log pi - min_k sum_m tau_m Q_k,m(s, a~pi) on frozen critics   (Eq. 24)
  V target     min_k Q_k(s, a~pi) - alpha log pi                                   (Eq. 23)
  Q target     r + gamma (1 - done) V-hat(s')                                      (Eq. 22)
  one Adam step for V and the Q's (and the encoder), one for the actor, a scalar Adam step for
  log alpha with the same closed-form gradient, Polyak averaging of V-hat (and the target encoder);
* TransSAC: windows of K (state, previous action) tokens gathered from the replay buffer, the
  last-token-only encoder of transformer_encoder.cpp (embedding, sinusoidal positions, one
  multi-head attention row with a key-padding mask, residual + layer norm, ReLU feed-forward of
  width 8 d_model, residual + layer norm), its output feeding the heads; gradients of the critic
  loss reach the encoder, the actor sees its output detached.

What is idiomatic PyTorch rather than ssmc's own tricks: per-module parameters with torch.optim.Adam
(foreach=True, its fastest CPU path) instead of one flat parameter tensor per optimiser, and
torch.randn / torch.randint for the noise and the batch indices.

Usage: sac_update_torch.py --algo sac|transsac --observation N --action A [--seconds S]
Prints one JSON line: milliseconds of CPU time per gradient step (median of repeats).
"""
import argparse
import json
import math
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import torch  # noqa: E402
import torch.nn as nn  # noqa: E402
import torch.nn.functional as F  # noqa: E402

LOG_STD_MIN, LOG_STD_MAX = -20.0, 2.0
LOG_PROB_CONSTANT = 0.5 * math.log(2.0 * math.pi) + 2.0 * math.log(2.0)


def mlp(inputs, hidden, outputs):
    layers, size = [], inputs
    for width in hidden:
        layers += [nn.Linear(size, width), nn.ReLU()]
        size = width
    layers.append(nn.Linear(size, outputs))
    return nn.Sequential(*layers)


class EnsembleCritic(nn.Module):
    """members x MLP evaluated with one batched matrix product per layer (ensemble_critic.cpp)."""

    def __init__(self, members, inputs, hidden, outputs):
        super().__init__()
        self.weights, self.biases = nn.ParameterList(), nn.ParameterList()
        size = inputs
        for width in list(hidden) + [outputs]:
            bound = 1.0 / math.sqrt(size)
            self.weights.append(nn.Parameter(torch.empty(members, size, width).uniform_(-bound, bound)))
            self.biases.append(nn.Parameter(torch.empty(members, 1, width).uniform_(-bound, bound)))
            size = width
        self.members = members

    def forward(self, x, frozen=False):
        x = x.unsqueeze(0).expand(self.members, x.shape[0], x.shape[1])
        last = len(self.weights) - 1
        for k, (w, b) in enumerate(zip(self.weights, self.biases)):
            if frozen:
                w, b = w.detach(), b.detach()
            x = torch.baddbmm(b, x, w)
            if k < last:
                x = torch.relu(x)
        return x


def positional_encoding(length, d, base):
    e = torch.empty(length, d)
    for p in range(length):
        for i in range(d // 2):
            angle = p / base ** (2 * i / d)
            e[p, 2 * i], e[p, 2 * i + 1] = math.sin(angle), math.cos(angle)
    return e


class LastTokenEncoder(nn.Module):
    """One post-norm encoder layer, computed for the last position only (transformer_encoder.cpp)."""

    def __init__(self, token, d, heads, expansion, window, base=10000.0):
        super().__init__()
        self.d, self.h = d, heads
        self.embed = nn.Linear(token, d)
        self.query = nn.Linear(d, d)
        self.key_value = nn.Linear(d, 2 * d)
        self.out = nn.Linear(d, d)
        self.ff1 = nn.Linear(d, expansion * d)
        self.ff2 = nn.Linear(expansion * d, d)
        self.norm1 = nn.LayerNorm(d)
        self.norm2 = nn.LayerNorm(d)
        self.register_buffer("positions", positional_encoding(window, d, base))

    def forward(self, tokens, padding):
        b, k, _ = tokens.shape
        d, h = self.d, self.h
        dh = d // h
        x = self.embed(tokens) + self.positions
        last = x[:, k - 1]
        q = self.query(last).view(b, h, 1, dh)
        kv = self.key_value(x).view(b, k, 2, h, dh).permute(2, 0, 3, 1, 4)
        keys, values = kv[0], kv[1]
        scores = torch.matmul(q, keys.transpose(-2, -1)) / math.sqrt(dh)
        scores = scores.masked_fill(padding.reshape(b, 1, 1, k), float("-inf"))
        heads = torch.matmul(torch.softmax(scores, -1), values).reshape(b, d)
        y = self.norm1(last + self.out(heads))
        return self.norm2(y + self.ff2(torch.relu(self.ff1(y))))


class Replay:
    """Flat float32 arrays of transitions with each slot's step within its episode."""

    def __init__(self, observation, action, rewards, transitions, episode_length=40, seed=3):
        g = torch.Generator().manual_seed(seed)
        u = lambda *shape: torch.rand(*shape, generator=g) * 2.0 - 1.0  # noqa: E731
        self.observation = u(transitions, observation)
        self.action = u(transitions, action)
        self.reward = u(transitions, rewards)
        self.next_observation = u(transitions, observation)
        self.terminated = torch.zeros(transitions, 1)
        self.episode_step = torch.arange(transitions) % episode_length
        self.size = transitions

    def windows(self, slots, k):
        """Tokens [B, K + 1, obs + act] and padding [B, K + 1] as SacAgent::gather_windows."""
        b = slots.shape[0]
        o, a = self.observation.shape[1], self.action.shape[1]
        tokens = torch.zeros(b, k + 1, o + a)
        padding = torch.ones(b, k + 1, dtype=torch.bool)
        step = self.episode_step[slots]
        for j in range(k):  # position k - 1 - j holds slot - j, whose previous action is slot - j - 1
            present = step >= j
            at = (slots - j).clamp(min=0)
            tokens[:, k - 1 - j, :o] = torch.where(present[:, None], self.observation[at], 0.0)
            has_previous = step >= j + 1
            before = (slots - j - 1).clamp(min=0)
            tokens[:, k - 1 - j, o:] = torch.where(has_previous[:, None], self.action[before], 0.0)
            padding[:, k - 1 - j] = ~present
        tokens[:, k, :o] = self.next_observation[slots]
        tokens[:, k, o:] = self.action[slots]
        padding[:, k] = False
        return tokens, padding


class Sac:
    def __init__(self, observation, action, rewards, transformer, hidden=(128, 128), batch=128,
                 lr=3e-3, gamma=0.9, kappa=0.005, alpha=0.2, d=32, window=4, heads=8, expansion=8):
        torch.manual_seed(1)
        self.transformer, self.batch, self.gamma, self.kappa, self.window = (
            transformer, batch, gamma, kappa, window)
        self.observation_size, self.action_size = observation, action
        feature = d if transformer else observation
        self.actor = mlp(feature, hidden, 2 * action)
        self.q = EnsembleCritic(2, feature + action, hidden, rewards)
        self.value = mlp(feature, hidden, rewards)
        self.value_target = mlp(feature, hidden, rewards)
        self.value_target.load_state_dict(self.value.state_dict())
        critics = list(self.value.parameters()) + list(self.q.parameters())
        self.soft_pairs = list(zip(self.value_target.parameters(), self.value.parameters()))
        if transformer:
            self.encoder = LastTokenEncoder(observation + action, d, heads, expansion, window)
            self.encoder_target = LastTokenEncoder(observation + action, d, heads, expansion, window)
            self.encoder_target.load_state_dict(self.encoder.state_dict())
            critics += list(self.encoder.parameters())
            self.soft_pairs += list(zip(self.encoder_target.parameters(), self.encoder.parameters()))
        self.actor_optimizer = torch.optim.Adam(self.actor.parameters(), lr=lr, foreach=True)
        self.critic_optimizer = torch.optim.Adam(critics, lr=lr, foreach=True)
        self.log_alpha, self.alpha_lr = math.log(alpha), lr
        self.alpha_m = self.alpha_v = 0.0
        self.alpha_steps = 0
        self.target_entropy = -1.0 * action
        self.weights = torch.tensor([[0.5, 0.5]])
        self.mean = torch.zeros(observation)
        self.inv_std = torch.ones(observation)

    def normalise(self, x):
        return ((x - self.mean) * self.inv_std).clamp(-10.0, 10.0)

    def features(self, tokens, padding, target):
        o = self.observation_size
        tokens = torch.cat([self.normalise(tokens[..., :o]), tokens[..., o:]], -1)
        return (self.encoder_target if target else self.encoder)(tokens, padding)

    def alpha_step(self, gradient, beta1=0.9, beta2=0.999, eps=1e-8):
        self.alpha_steps += 1
        self.alpha_m = beta1 * self.alpha_m + (1 - beta1) * gradient
        self.alpha_v = beta2 * self.alpha_v + (1 - beta2) * gradient * gradient
        m_hat = self.alpha_m / (1 - beta1 ** self.alpha_steps)
        v_hat = self.alpha_v / (1 - beta2 ** self.alpha_steps)
        self.log_alpha -= self.alpha_lr * m_hat / (math.sqrt(v_hat) + eps)

    def gradient_step(self, replay):
        slots = torch.randint(replay.size, (self.batch,))
        reward, terminated, action = replay.reward[slots], replay.terminated[slots], replay.action[slots]
        if self.transformer:
            tokens, padding = replay.windows(slots, self.window)
            k = self.window
            x = self.features(tokens[:, :k], padding[:, :k], False)
            with torch.no_grad():
                x_next = self.features(tokens[:, 1:], padding[:, 1:], True)
        else:
            x = self.normalise(replay.observation[slots])
            x_next = self.normalise(replay.next_observation[slots])
        x_detached = x.detach()
        alpha = math.exp(self.log_alpha)

        mean, log_std = self.actor(x_detached).chunk(2, -1)
        log_std = log_std.clamp(LOG_STD_MIN, LOG_STD_MAX)
        noise = torch.randn_like(mean)
        u = torch.addcmul(mean, torch.exp(log_std), noise)
        pi_action = torch.tanh(u)
        gaussian = noise.square().mul_(-0.5).sub_(LOG_PROB_CONSTANT) - log_std
        log_prob = torch.add(gaussian, u + F.softplus(-2.0 * u), alpha=2.0).sum(-1, keepdim=True)
        q_pi = self.q(torch.cat([x_detached, pi_action], -1), frozen=True)
        q_min = (q_pi * self.weights).sum(-1, keepdim=True).min(0)[0]
        actor_loss = (alpha * log_prob - q_min).mean()
        self.actor_optimizer.zero_grad()
        actor_loss.backward()
        self.actor_optimizer.step()

        log_prob = log_prob.detach()
        v_target = (q_pi.detach().min(0)[0] - alpha * log_prob).detach()
        with torch.no_grad():
            q_target = reward + self.gamma * (1.0 - terminated) * self.value_target(x_next)
        critic_loss = (0.5 * (self.q(torch.cat([x, action], -1)) - q_target).pow(2).sum(-1).mean(-1).sum()
                       + 0.5 * (self.value(x) - v_target).pow(2).sum(-1).mean())
        self.critic_optimizer.zero_grad()
        critic_loss.backward()
        self.critic_optimizer.step()

        entropy_gap = log_prob.mean().item() + self.target_entropy
        alpha_loss = -self.log_alpha * entropy_gap
        self.alpha_step(-entropy_gap)

        with torch.no_grad():
            for target, source in self.soft_pairs:
                target.mul_(1.0 - self.kappa).add_(source, alpha=self.kappa)
        return (critic_loss.item(), actor_loss.item(), alpha_loss, alpha, q_min.detach().mean().item())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--algo", choices=["sac", "transsac"], required=True)
    parser.add_argument("--observation", type=int, required=True)
    parser.add_argument("--action", type=int, required=True)
    parser.add_argument("--rewards", type=int, default=2)
    parser.add_argument("--seconds", type=float, default=1.0, help="CPU time per repeat")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.set_num_interop_threads(1)
    torch.set_flush_denormal(True)
    agent = Sac(args.observation, args.action, args.rewards, args.algo == "transsac")
    replay = Replay(args.observation, args.action, args.rewards, 4000)
    for _ in range(20):
        agent.gradient_step(replay)
    times = []
    for _ in range(args.repeats):
        steps, start = 0, time.process_time()
        while time.process_time() - start < args.seconds:
            agent.gradient_step(replay)
            steps += 1
        times.append(1e3 * (time.process_time() - start) / steps)
    times.sort()
    print(json.dumps({"algo": args.algo, "ms_per_step": times[len(times) // 2], "repeats": times,
                      "torch": torch.__version__, "threads": torch.get_num_threads()}))


if __name__ == "__main__":
    main()
