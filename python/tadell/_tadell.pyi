"""Type stubs of tadell's compiled part (python/*.cc): the parameter names and types
of every function and class, for editors and type checkers. Arrays are NumPy
arrays of float64 (anything np.asarray takes is accepted); each function
checks its arguments and raises ValueError (or TypeError) naming the one that
is wrong. tests/python_module/test_packaging.py checks that these names are
the module's."""

from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

# The supervised family's functions; tadell.supervised wraps each with its
# signature and docstring (help(tadell.supervised.rmse)).
_supervised: Any

Array = NDArray[np.float64]

class _Learner:
    """A dictionary learner of the method registry (see tadell.TaDeLL)."""
    def __init__(self, method: str, policy_dim: int, descriptor_dim: int, seed: int,
                 theta_init: Optional[ArrayLike], constant_features: int,
                 options: Mapping[str, Any]) -> None: ...
    def observe(self, task: int, alpha: ArrayLike, gamma: ArrayLike,
                phi: Optional[ArrayLike] = None) -> None:
        """One presentation of task `task`; gamma must be symmetric PSD."""
    def finish(self) -> None:
        """The batch learners' fit over every observation."""
    def theta(self, task: int) -> Array:
        """L s(task); KeyError for a task never observed."""
    def zero_shot(self, phi: ArrayLike) -> tuple[Array, Array]:
        """(theta~, s~) of Alg. 2."""
    def model(self) -> dict[str, Any]:
        """L, D, codes, rhos, mu, zero_shot_mu, lambda, objective."""
    def options(self) -> dict[str, Any]:
        """Every option's value, defaults included."""
    @property
    def method(self) -> str: ...
    @property
    def uses_descriptors(self) -> bool: ...
    @property
    def has_zero_shot(self) -> bool: ...
    @property
    def tasks(self) -> set[int]: ...
    @property
    def policy_dim(self) -> int: ...
    @property
    def descriptor_dim(self) -> int: ...

def lasso(gram: ArrayLike, c: ArrayLike, mu: float, *, tolerance: float = ...,
          max_iterations: int = ...) -> Array:
    """s = argmin s'Gs - 2 s'c + mu ||s||_1 (coordinate descent; docs/method.md, 4.2)."""

def method_names() -> list[str]:
    """Every registered method."""

class Task:
    """A task: its parameters (in the spec's order) and its start state."""
    @property
    def params(self) -> dict[str, float]: ...
    @property
    def x0(self) -> Array: ...

class Domain:
    """A registered domain (tadell.domain_names())."""
    def __init__(self, name: str) -> None: ...
    @property
    def spec(self) -> dict[str, Any]: ...
    @property
    def name(self) -> str: ...
    def task(self, params: Union[Sequence[float], Mapping[str, float]],
             x0: Optional[ArrayLike] = None) -> Task:
        """A task of this domain with the given parameters (and start state)."""
    def sample_task(self, seed: int, stream: Sequence[Union[int, str]] = ()) -> Task:
        """A task drawn as the CLI draws one from the stream (seed, *stream)."""
    def derivative(self, task: Task, x: ArrayLike, u: ArrayLike) -> Array: ...
    def step(self, task: Task, x: ArrayLike, u: ArrayLike) -> Array: ...
    def failed(self, x: ArrayLike) -> bool: ...
    def linearize(self, task: Task) -> tuple[Array, Array]: ...
    def lqr_policy(self, task: Task, action_cost: float = 0.1) -> Array: ...
    def simulate(self, task: Task, theta: ArrayLike, x0: Optional[ArrayLike] = None,
                 sigma: float = 0.0, steps: int = 100, seed: int = 1, action_cost: float = 0.1,
                 fail_reward: float = -10.0) -> dict[str, Any]: ...
    def rollouts(self, task: Task, theta: ArrayLike, episodes: int, seed: int,
                 stream: Sequence[Union[int, str]] = (), **options: Any) -> dict[str, Any]: ...

def domain_names() -> list[str]:
    """Every registered domain."""

class PolicyGradient:
    """Policy gradient on one task with the CLI's pg options."""
    def __init__(self, domain: Union[str, Domain], task: Task, **options: Any) -> None: ...
    def iterate(self, theta: ArrayLike, seed: int,
                stream: Sequence[Union[int, str]] = ()) -> dict[str, Any]: ...
    def hessian(self, theta: ArrayLike, seed: int,
                stream: Sequence[Union[int, str]] = ()) -> Array: ...
    def evaluate(self, theta: ArrayLike, episodes: int, seed: int,
                 stream: Sequence[Union[int, str]] = ()) -> float: ...
    def options(self) -> dict[str, Any]: ...

def enac(psi: ArrayLike, disc_return: ArrayLike) -> Array:
    """eNAC's natural gradient w (docs/method.md, section 3)."""

def reinforce(psi: ArrayLike, disc_return: ArrayLike) -> Array:
    """REINFORCE's gradient with the optimal baseline."""

def hessian_gamma(weighted_xx: ArrayLike, episodes: int, sigma: float, action_dim: int,
                  diagonal: bool = False, ridge: float = 1e-6,
                  normalize: bool = False) -> Array: ...

class DescriptorMap:
    """Task descriptors phi(m) (docs/method.md, section 1)."""
    def __init__(self, domain: Union[str, Domain], train_tasks: Sequence[Task],
                 **options: Any) -> None: ...
    def phi(self, task: Task) -> Array: ...
    @property
    def dim(self) -> int: ...
    def options(self) -> dict[str, Any]: ...

def learner_seed(seed: int, trial: int, method: str) -> int:
    """The stream root of a method's learner in a CLI run's trial."""

def lifelong_schedule(seed: int, trial: int, n: int) -> list[int]:
    """A CLI trial's order of training tasks."""

def load_yaml(file: str) -> Any:
    """A YAML file (a run's config.yaml) as dicts, lists and scalars."""
