"""needlesteer: closed-loop steering of bevel-tip flexible needles along helical paths
(Hauser et al., RSS 2009), the Rust library from Python.

Units and frames: rigid-tissue lengths are in the needle's unit (units of the curvature
radius r by default, radius=1.0), twist rates in rad per length unit. The tip frame has z
forward and y the bevel direction; a pose is a 4 x 4 homogeneous matrix mapping tip-frame
coordinates to the world. The deformable-tissue trial returns the millimetre, second and
newton fields of `needlesteer tissue --json`, and the needle polyline in metres.
Bad input raises ValueError with the library's one-line message.
"""

from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Array = npt.NDArray[np.float64]

def helix(twist: float, distance: float, radius: float = 1.0) -> Tuple[Array, Array]:
    """The tip frame after inserting `distance` at constant `twist` from the identity
    (eq. (5) with the errata): a (3, 3) rotation R (tip axes as columns) and a (3,)
    position p. Lengths in the unit of `radius`, twist in rad per length unit."""

class Box:
    """An axis-aligned box, lengths in the needle's unit: the workspace bounds, or an
    obstacle."""
    min: Tuple[float, float, float]
    max: Tuple[float, float, float]
    def __init__(self, min: Tuple[float, float, float], max: Tuple[float, float, float]) -> None: ...

class Sphere:
    """A spherical obstacle, lengths in the needle's unit."""
    center: Tuple[float, float, float]
    radius: float
    def __init__(self, center: Tuple[float, float, float], radius: float) -> None: ...

class Capsule:
    """A capsule obstacle (a vessel): the segment a-b swept by `radius`."""
    a: Tuple[float, float, float]
    b: Tuple[float, float, float]
    radius: float
    def __init__(self, a: Tuple[float, float, float], b: Tuple[float, float, float], radius: float) -> None: ...

Obstacle = Union[Sphere, Box, Capsule]

class Command:
    """One command for the robot: insert `insertion` while twisting at `twist_rate`,
    with the step's instrumentation."""
    twist_rate: float
    """Twist rate at the base, rad per length unit."""
    insertion: float
    """Insertion for this iteration, length units."""
    current_distance: float
    """The current tip-target distance, length units."""
    predicted_distance: float
    """The best proposal's predicted closest distance, length units."""
    predicted_insertion: float
    """The insertion at which it is predicted, length units."""
    proposal: str
    """"helix" or "maneuver"."""
    nodes: int
    """Branch-and-bound nodes searched."""
    elapsed_us: float
    """Wall time of the step, microseconds."""
    cut_short: bool
    """Whether the deadline cut the search short."""

class Done:
    """The controller has ended the trial; it carries no command."""
    termination: str
    """Why: "converged", "blocked" or "stalled"."""
    current_distance: float
    predicted_distance: float
    nodes: int
    elapsed_us: float

class Controller:
    """The model-predictive helical controller (Section IV): call step(tip_pose, target)
    at every image, execute the Command it returns, stop at Done. None options take the
    paper's default scaled by `radius` (refresh 0.02 r, epsilon 0.002 r, maximum twist
    10 pi / r)."""
    def __init__(
        self,
        radius: float = 1.0,
        max_twist: Optional[float] = None,
        helices: int = 100,
        refresh: Optional[float] = None,
        epsilon: Optional[float] = None,
        maneuver: bool = True,
        refine: bool = True,
        full_refresh: bool = False,
        workspace: Optional[Box] = None,
        obstacles: Sequence[Obstacle] = (),
        margin: float = 0.0,
        deadline_us: Optional[float] = None,
    ) -> None: ...
    def step(self, tip_pose: Array, target: Array) -> Union[Command, Done]:
        """One iteration from the imaged tip pose ((4, 4), tip frame to world) and
        target ((3,), world frame)."""
    def reset(self) -> None:
        """Forget the previous selection, maneuver phase, stall watch and filters."""
    @property
    def config(self) -> Dict[str, Any]:
        """The configuration (the scenario file's [controller] keys)."""

class TrialResult:
    """A finished rigid-tissue trial."""
    final_error: float
    """Tip-target distance at the end, length units."""
    final_error_pct_r: float
    iterations: int
    inserted_length: float
    termination: str
    nodes: int
    mean_step_us: float
    max_step_us: float
    collided: bool
    rotation: float  # total base rotation, rad
    @property
    def trace(self) -> Dict[str, npt.NDArray[Any]]:
        """1-D arrays s, x, y, z, twist, iteration (a row at least every 0.005 r)."""
    def to_dict(self) -> Dict[str, Any]: ...

def steer(
    target: Array,
    radius: float = 1.0,
    max_twist: Optional[float] = None,
    helices: int = 100,
    refresh: Optional[float] = None,
    epsilon: Optional[float] = None,
    maneuver: bool = True,
    refine: bool = True,
    full_refresh: bool = False,
    workspace: Optional[Box] = None,
    obstacles: Sequence[Obstacle] = (),
    margin: float = 0.0,
    deadline_us: Optional[float] = None,
    perturbations: Optional[Dict[str, Any]] = None,
    seed: int = 0,
    trace: bool = True,
    controller: str = "helical-mpc",
) -> TrialResult:
    """One closed-loop rigid-tissue trial from the identity pose toward `target`, as
    `needlesteer steer` runs it. `perturbations` is the scenario file's [perturbations]
    table as a dict, e.g. {"target_noise": 0.02}. `controller`: "helical-mpc",
    "helical-mpc-paper", "helical-mpc-robust", "sliding-mode" or "duty-cycling" (a
    baseline under the same limits; it ignores the workspace)."""

def baselines(grid: int = 6, seed: Optional[int] = None, tissue: bool = False) -> Dict[str, Any]:
    """The controllers side by side, as `needlesteer experiment baselines --json`:
    {"rows": [...]}, one row per controller and condition (mean_pct_r, success_rate,
    rotation_rad, ...; the FEM scenes with tissue=True, in mm). Releases the GIL."""

def run_scenario(path: str, grid: Optional[int] = None, threads: Optional[int] = None) -> Dict[str, Any]:
    """Every trial of a scenario file: run --json's row fields plus "trials", a dict of
    per-trial arrays (index, x, y, z, final_error, iterations, inserted_length) and a
    list "termination". Releases the GIL; Ctrl-C raises KeyboardInterrupt."""

def tissue_trial(scene: str = "fig8", mode: str = "closed", cells: Optional[int] = None,
                 step_threads: Optional[str] = None) -> Dict[str, Any]:
    """One deformable-tissue trial of a built-in scene ("fig8", "fig1", "fig8-imaging")
    or a scene file, closed or open loop: tissue --json's fields plus "trace" (arrays at
    every refresh, mm) and "needle" ((n, 3) array, m). cells overrides the hexes per
    side (default: the scene's, 12, 2197 nodes, about 5 s); step_threads the threads per
    step ("auto", "one" or "two"; the same results either way). Releases the GIL;
    Ctrl-C raises KeyboardInterrupt."""
