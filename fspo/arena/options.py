"""What the arena env adds on top of the task: shaping and extra observations, one list.

`ArenaOptions` is the single place where these options are named and their defaults set. The
registered `fspo/Arena-v0` (`fspo.arena.make.make_arena`) takes exactly these names as
keywords, and `fspo.config.TrainConfig` carries the same fields with the same defaults, so
the env a user makes with `gymnasium.make` is the env `fspo train` learns on unless the user
asks otherwise.

Light on purpose: no gymnasium, no numpy, no pybullet (the config imports it).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any, Literal, get_args

# The choices, written once as the Literal types that TrainConfig's fields use (mypy reads
# only spelled-out values in a Literal) and as tuples for the checks and argparse below.
Shaping = Literal["none", "rm", "rm+distance"]
Distance = Literal["geodesic", "euclidean"]
RmPotential = Literal["stages", "value"]
EpsilonEncoding = Literal["argmax", "share"]
FailurePotential = Literal["auto", "kept", "zero"]
SHAPINGS: tuple[str, ...] = get_args(Shaping)
DISTANCES: tuple[str, ...] = get_args(Distance)
RM_POTENTIALS: tuple[str, ...] = get_args(RmPotential)
EPSILON_ENCODINGS: tuple[str, ...] = get_args(EpsilonEncoding)
FAILURE_POTENTIALS: tuple[str, ...] = get_args(FailurePotential)


@dataclass(frozen=True)
class ArenaOptions:
    # Potential-based shaping F = shaping_gamma * Phi(s') - Phi(s) added to the RM reward:
    # "none", "rm" (Phi from the reward machine alone) or "rm+distance" (minus the distance to
    # go). Metrics always use the raw info["rm_reward"].
    shaping: Shaping = "rm+distance"
    # The discount g of F. Ng et al.'s invariance of optimal policies holds only when g equals the
    # learner's gamma (0.99); with 0.999 optimal policies may change. Kept because with 0.99 PPO
    # did worse (delivery 0 % complete vs 100 %, case2 72 % vs 100 %): fspo.arena.shaping's
    # docstring and the README's section Shaping give the measurement.
    shaping_gamma: float = 0.999
    # Phi(s') on a step that ends the episode other than at a reward machine's goal (a
    # violation, an LDBA's rejecting sink, a collision with terminate_on_collision): "kept",
    # the state left keeps its potential and the step pays no shaping (F = 0); "zero", Phi(s')
    # = 0 as at the goal, which pays -Phi(s) > 0 for ending there. "auto": kept on an LDBA
    # product (whose violation reward is 0, so the cash-in was its only price, and a positive
    # one), zero on a reward machine (measured: with kept, reach_avoid met its target in 1 seed
    # of 6 against 4, and two of its evaluations completed nothing). fspo.arena.shaping, "Ends
    # that fail"
    failure_potential: FailurePotential = "auto"
    # k of the "rm+distance" potential: Phi -= k * distance to go / arena diagonal
    distance_weight: float = 100.0
    # how that distance is measured: "geodesic" (around obstacles, to the end of the task) or
    # "euclidean" (straight line to the next region)
    distance: Distance = "geodesic"
    # the RM part of Phi: "stages" = -stage_weight * stages left, "value" = V*(q) of the RM alone
    rm_potential: RmPotential = "stages"
    stage_weight: float = 20.0
    # observe the direction and length of the geodesic way to go (fspo.arena.guide): map
    # knowledge (a planner's direction) that the paper's agent does not have
    guide: bool = True
    # geodesic steps cost 1 + halo_weight * c(d) / c_max: > 0 leads the shaping and the guide
    # away from obstacles (a safety prior); 0 = pure path length
    halo_weight: float = 4.0
    # the halo also around the regions a way keeps out of (`G !h`'s hazard): the way to go
    # keeps d_safe from them as from obstacles, instead of grazing them (issue 9)
    region_halo: bool = False
    # an LDBA task's automaton cut to its arena: the states from which no label set that some
    # point of the arena has leads to an accepting cycle (`G(a -> F(b & c))` after a, where b
    # and c never overlap) become the rejecting sink: an epsilon-move into one is not offered,
    # a letter-move into one ends the episode as a violation. false: such states are kept,
    # and an episode in one runs to the time limit without a visit
    dead_states_sink: bool = True
    # an LDBA task's epsilon-move is taken only if its successor survives the labels where the
    # step ends; a guess those labels reject at once (`F G a`'s "a from now on", taken outside
    # a) is the step's letter-move from the state itself instead. No strategy loses by it: such
    # a guess ends the episode in the rejecting sink, whose value no other choice is below
    # (fspo.arena.ldba_wrapper). false: the guess is taken and the episode ends there
    epsilon_lookahead: bool = False
    # how the action chooses among a state's epsilon-successors (fspo.arena.ldba_wrapper):
    # "argmax", one entry per successor, the largest > 0 taken; "share", one entry whose
    # (0, 1] is cut in one share per successor (a neighbouring share is drawn under noise:
    # beem-01-w `(G F b & G F a) -> G F c` 93 % satisfied with it, 100 % with argmax). The
    # same single entry where no state has two successors
    epsilon_encoding: EpsilonEncoding = "argmax"
    time_aware: bool = False

    def __post_init__(self) -> None:
        problems = self.problems()
        if problems:
            raise ValueError("; ".join(problems))

    def problems(self) -> list[str]:
        # types first: a string where a number belongs would otherwise fail deep inside a
        # wrapper (issue 8: make_arena's errors name the option)
        out = [f"{f.name} must be {_KINDS.get(str(f.type), 'a string')}, got "
               f"{getattr(self, f.name)!r}"
               for f in fields(self) if not _is(getattr(self, f.name), str(f.type))]
        if out:
            return out
        for name, allowed in (("shaping", SHAPINGS), ("distance", DISTANCES),
                              ("rm_potential", RM_POTENTIALS),
                              ("epsilon_encoding", EPSILON_ENCODINGS),
                              ("failure_potential", FAILURE_POTENTIALS)):
            if getattr(self, name) not in allowed:
                out.append(f"{name} {getattr(self, name)!r} is not one of {', '.join(allowed)}")
        if not 0.0 < self.shaping_gamma < 1.0:
            out.append(f"shaping_gamma must be in (0, 1), got {self.shaping_gamma}")
        if self.halo_weight < 0:
            out.append(f"halo_weight must be >= 0, got {self.halo_weight}")
        return out

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


# what a field's annotation asks for, in words; the other fields are Literals of strings
_KINDS = {"bool": "true or false", "float": "a number"}


def _is(value: Any, annotation: str) -> bool:
    if annotation == "bool":
        return isinstance(value, bool)
    if annotation == "float":
        return isinstance(value, int | float) and not isinstance(value, bool)
    return isinstance(value, str)


OPTION_NAMES = tuple(f.name for f in fields(ArenaOptions))
