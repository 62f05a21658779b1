"""The product of an env that labels its states with an LDBA (issue 9, part 2): the tasks whose
formula no finite prefix decides (`G F a`, `F G a`, `G(a -> F b)`), which have no reward machine.

The product's state is the env's and the LDBA state q, appended to the observation one-hot as
the RM state is (one entry per LDBA state, then one for the rejecting sink). A step from q:

1. The epsilon-move, the agent's choice. Where the LDBA has epsilon-moves, the action has
   entries after the env's, u in [-1, 1] each, which choose among q's epsilon-successors
   e_0 < ... < e_{m-1} (`encoding`, the option `epsilon_encoding`):
   - "argmax" (the default): one entry per successor, as many as the most any state has
     (`width`); the largest of q's m entries, u_j, takes e_j if u_j > 0, else no move (a tie,
     as when the learner's clip to [-1, 1] sets two entries to 1, goes to the first). A
     policy holds a choice by the entries' means apart, whatever the noise on each.
   - "share" (the first encoding; runs recorded before the option read back with it): one
     entry u; u <= 0 takes none, u in (0, 1] takes e_j, j = min(m - 1, floor(u m)) ((0, 1]
     cut in m equal parts). Under exploration noise around a share's middle the neighbouring
     share is drawn too: on `G F a -> G F b` a policy meaning e_0 ("never a again", a visit
     each step) drew e_1 ("b again and again") in 15 % of its episodes, and stood there
     without a visit.
   Where every state has at most one successor, the two are the same single entry. In a state
   without epsilon-moves the entries do nothing. An LDBA without any (`G F a`'s is
   deterministic) adds none.
2. The env steps with the rest of the action, and the labels of the state it reaches move the
   LDBA: q' = `ldba.step(e_j or q, labels)`, or the rejecting sink where the LDBA has no edge.
   With `lookahead` (the option `epsilon_lookahead`), a move whose successor has no edge on
   those labels is not taken: the step is q's own letter-move, as with u <= 0.
3. The step is *accepting* when q' is an accepting state of the LDBA (ltl2rm builds state-based
   Buchi acceptance: the step's transition enters an accepting state; an epsilon-move alone
   never is one). Staying in `a` under `G F a` is accepting at every step.

Why action entries, and why in the same step as the motion. In the product MDP of Hahn et al.
(2019) and Bozkurt et al. (2020) epsilon-moves are extra actions that change q and leave the
env's state alone. The learners here are Gaussian over a Box: a discrete action would need
another policy head in every algorithm, while Box entries thresholded here are learned like
the wheel commands (a random policy takes an offered move half the time where q has one
successor; with argmax and two, 3/4). One entry per successor, the largest taken, is a
discrete choice by Gaussian scores (a Thurstone model): a policy is as sure of it as its
entries' means are apart in units of their noise, where one entry cut in shares caps that at
half a share's width for every successor but the last. Taking the move by a fixed
rule in the env instead (at the first chance, say) would not be the agent's choice, and loses:
under `F G a`, jumping to `G a` at the first `a` fails where `a` holds only for a while.
Folding the move into the next motion step loses no strategy of the product MDP: epsilon-moves
lead from the initial component into the accepting one, which has none, so a run never takes
two in a row, and no step is spent standing still for the automaton's bookkeeping.

Why the lookahead loses nothing. A move that the step's own labels reject ends the episode in
the rejecting sink, with `violation_reward` <= 0 and nothing after it: no choice of the
product has a lower value, so replacing that outcome by q's letter-move (itself a choice the
agent had) leaves the optimal value, and the probability of satisfaction, as they are; and the
run it makes is still a run of the LDBA (the move left out, as the agent may), so an accepted
product run is still a word of the formula. What it changes is learning: under `F G a` a
fresh policy guesses "a from now on" outside a on half its steps, and without the lookahead
each such guess is an episode lost; with it, only a guess taken in a and then broken by
leaving a ends one. This is the letter-by-letter form of the arena cut (`dead_states_sink`:
states no label set of the arena saves), which it complements.

Reward and discount: the probability of satisfaction. Bozkurt et al. ("Control synthesis from
linear temporal logic specifications using model-free reinforcement learning", ICRA 2020,
arXiv:1909.07299) pay 1 - gamma_B on entering an accepting state and 0 otherwise, and discount
by gamma_B on those steps and gamma on the others (0 < gamma_B < gamma < 1); their main result:
as gamma -> 1 with (1 - gamma) / (1 - gamma_B) -> 0, a policy optimal for this discounted return
maximises the probability that the product run is accepted, which over the LDBA's
epsilon-choices is the probability of satisfying the formula. (Hahn et al., "Omega-regular
objectives in model-free reinforcement learning", TACAS 2019, reach the same objective by
ending the episode with reward 1 with probability 1 - zeta on each accepting transition.) Here
the env pays `accepting_reward` (default 100) per accepting step and 0 otherwise, their reward
times the constant accepting_reward / (1 - gamma_B), so the same policies are optimal, and it
reports `info["accepting"]`: THE LEARNER applies gamma_B on accepting steps and gamma on the
others from its own config, so the reward here is the plain per-visit reward, not
pre-discounted. The rejecting sink (no edge on the step's letter) ends the episode
(terminated) with `violation_reward`, default 0: in the product no accepting step can follow
it, its value is 0, so ending there with 0 keeps the objective above; a negative one punishes
violations beyond the satisfaction they lose. For a deterministic LDBA (`G F a & G !h`) the
sink is a violation of the formula; after an epsilon-move it is a failed guess (`F G a`:
jumped to `G a`, then left a), which the agent's run cannot recover from either.

Episodes end only by the time limit, the rejecting sink, or the env's own end (a collision
with `terminate_on_collision`); never on acceptance. An episode is *satisfied* with at least
`satisfied_after` accepting steps and no violation: `is_success` says so at every step, so the
last step's is the episode's verdict (README, LDBA tasks).

Info it adds: `ldba_state` (q' after the step; `len(ldba.states)` is the rejecting sink),
`accepting`, `accepting_visits` (accepting steps so far in the episode), `epsilon` (an
epsilon-move was taken this step), `rm_reward` (the raw task reward above, also the wrapper's
reward), `is_success`, `violation` (the step entered the rejecting sink).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from fspo.arena.options import EPSILON_ENCODINGS
from ltl2rm.automata import LDBA


class LDBAProductWrapper(gym.Wrapper):
    """Reward per accepting visit of the LDBA; LDBA state one-hot after the env's observation;
    one more action entry for the epsilon-moves where the LDBA has any."""

    def __init__(self, env: gym.Env, ldba: LDBA, *, accepting_reward: float = 1.0,
                 violation_reward: float = 0.0, satisfied_after: int = 2,
                 lookahead: bool = False, encoding: str = "argmax") -> None:
        super().__init__(env)
        base, acts = env.observation_space, env.action_space
        if not isinstance(base, gym.spaces.Box) or not isinstance(acts, gym.spaces.Box):
            raise ValueError(f"LDBAProductWrapper needs Box spaces, got {base} and {acts}")
        if satisfied_after < 1:
            raise ValueError(f"satisfied_after must be >= 1, got {satisfied_after}")
        self.ldba = self.automaton = ldba
        self.accepting_reward = float(accepting_reward)
        self.violation_reward = float(violation_reward)
        self.satisfied_after = satisfied_after
        self.lookahead = lookahead
        n = len(ldba.states)
        self.sink = n
        self.observation_space = gym.spaces.Box(
            np.concatenate((base.low, np.zeros(n + 1, dtype=np.float32))),
            np.concatenate((base.high, np.ones(n + 1, dtype=np.float32))),
            dtype=np.float32,
        )
        # per state (the sink last): its epsilon-successors, in order
        self._eps = (*(tuple(sorted(ldba.epsilon_successors(q))) for q in range(n)), ())
        if encoding not in EPSILON_ENCODINGS:
            raise ValueError(f"encoding {encoding!r} is not one of "
                             f"{', '.join(EPSILON_ENCODINGS)}")
        self.encoding = encoding
        # the action entries after the env's: none, one (share), or one per successor (argmax)
        most = max(len(e) for e in self._eps)
        self.width = min(most, 1) if encoding == "share" else most
        if self.width:
            self.action_space = gym.spaces.Box(
                np.append(acts.low, np.full(self.width, -1.0, np.float32)).astype(np.float32),
                np.append(acts.high, np.ones(self.width, np.float32)).astype(np.float32),
                dtype=np.float32,
            )
        self._accepting = (*(q in ldba.accepting for q in range(n)), False)
        self._eye = np.eye(n + 1, dtype=np.float32)
        # labels -> the letter-move of every state (the sink stays), cached as the RM's rows
        self._moves: dict[frozenset[str], tuple[int, ...]] = {}
        self._q = ldba.initial
        self._visits = 0

    def epsilon_move(self, q: int, u: float | Sequence[float]) -> int | None:
        """The epsilon-successor that the action's epsilon entries u (a number where there is
        one) take from q (None: no move)."""
        successors = self._eps[q]
        entries = np.atleast_1d(np.asarray(u, dtype=np.float64))
        if not successors:
            return None
        m = len(successors)
        if self.encoding == "share":
            x = float(entries[0])
            if not x > 0.0:  # NaN takes none either
                return None
            return successors[min(m - 1, int(min(x, 1.0) * m))]
        mine = entries[:m]
        j = int(np.argmax(mine))  # a NaN is the argmax and is not > 0: no move
        return successors[j] if mine[j] > 0.0 else None

    def epsilon_entries(self, q: int, jump: int | None) -> np.ndarray:
        """The action's epsilon entries that take `jump` from q (None: no move), the
        inverse of `epsilon_move`: the scripted planner's side."""
        out = np.full(self.width, -1.0, np.float32)
        if jump is None:
            return out
        successors = self._eps[q]
        j = successors.index(jump)
        if self.encoding == "share":
            out[0] = (j + 0.5) / len(successors)
        else:
            out[j] = 1.0
        return out

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(seed=seed, options=options)
        self._q, self._visits = self.ldba.initial, 0
        info = {**info, "ldba_state": self._q, "accepting": False, "accepting_visits": 0,
                "epsilon": False, "rm_reward": 0.0, "is_success": False, "violation": False}
        return np.concatenate((obs, self._eye[self._q])), info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        jump = None
        if self.width:
            action = np.asarray(action)
            jump = self.epsilon_move(self._q, action[-self.width:])
            action = action[:-self.width]
        obs, _, terminated, truncated, info = self.env.step(action)
        q = self._q if jump is None else jump
        nxt = self._letter_move(q, info["labels"])
        if jump is not None and self.lookahead and nxt == self.sink:
            # the guess dies on the labels the step ends on: the letter-move from q instead
            q, jump = self._q, None
            nxt = self._letter_move(q, info["labels"])
        accepting = self._accepting[nxt]
        violated = nxt == self.sink and q != self.sink
        self._q = nxt
        self._visits += accepting
        reward = (self.accepting_reward if accepting
                  else self.violation_reward if violated else 0.0)
        info["ldba_state"] = nxt
        info["accepting"] = accepting
        info["accepting_visits"] = self._visits
        info["epsilon"] = jump is not None
        info["rm_reward"] = reward
        info["is_success"] = self._visits >= self.satisfied_after and nxt != self.sink
        info["violation"] = violated
        terminated = bool(terminated or nxt == self.sink)
        return np.concatenate((obs, self._eye[nxt])), reward, terminated, truncated, info

    def _letter_move(self, q: int, labels: frozenset[str]) -> int:
        row = self._moves.get(labels)
        if row is None:  # first time these labels occur: every state's move, cached
            steps = (self.ldba.step(p, labels) for p in range(self.sink))
            row = self._moves[labels] = (*(self.sink if t is None else t for t in steps),
                                         self.sink)
        return row[q]
