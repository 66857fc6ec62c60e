//! Python bindings of needlesteer (`import needlesteer`): a thin layer over the Rust
//! crates, numpy arrays in and out. No logic is re-implemented here.
//!
//! Units and frames are those of the Rust API and the CLI: rigid-tissue lengths are in
//! the needle's unit (units of the curvature radius `r` by default, `radius=1.0`), twist
//! rates in rad per length unit; the tip frame has `z` forward and `y` the bevel
//! direction; a pose is a 4 × 4 homogeneous matrix mapping tip-frame coordinates to the
//! world. The deformable-tissue trial takes a scene in centimetres and returns SI (m, s)
//! and the millimetre fields of `needlesteer tissue --json`.

use nalgebra::{Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use needlesteer_control::{
    Controller as RustController, ControllerConfig, Estimate, Selected, Step, StepPolicy, Workspace,
};
use needlesteer_experiments::baselines::ControllerKind;
use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_experiments::{paper, Scenario};
use needlesteer_fem::StepThreads;
use needlesteer_math::{Helix, Pose};
use needlesteer_sim::{Perturbations, Trial, TrialConfig};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyKeyboardInterrupt, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A library error as a Python `ValueError` (bad input) with the library's one-line
/// message.
fn err(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The variant of the library's enum `T` named `value`, by the names its files use
/// (serde's): a `ValueError` naming the argument `what`, the value and the names
/// expected otherwise.
fn variant<T: serde::de::DeserializeOwned>(what: &str, value: &str) -> PyResult<T> {
    use serde::de::IntoDeserializer;
    T::deserialize(IntoDeserializer::<serde::de::value::Error>::into_deserializer(value))
        .map_err(|e| PyValueError::new_err(format!("invalid {what} '{value}': {e}")))
}

fn point(a: &PyReadonlyArray1<'_, f64>, name: &str) -> PyResult<Point3<f64>> {
    let s = a.as_slice().map_err(err)?;
    match s {
        [x, y, z] => Ok(Point3::new(*x, *y, *z)),
        _ => Err(PyValueError::new_err(format!(
            "{name} must have shape (3,), got {} values",
            s.len()
        ))),
    }
}

fn pose(a: &PyReadonlyArray2<'_, f64>) -> PyResult<Pose> {
    let m = a.as_array();
    if m.shape() != [4, 4] {
        return Err(PyValueError::new_err(format!(
            "tip_pose must have shape (4, 4), got {:?}",
            m.shape()
        )));
    }
    let r = Matrix3::from_fn(|i, j| m[[i, j]]);
    let t = Vector3::new(m[[0, 3]], m[[1, 3]], m[[2, 3]]);
    if !(r.iter().all(|v| v.is_finite()) && t.iter().all(|v| v.is_finite())) {
        return Err(PyValueError::new_err("tip_pose must be finite"));
    }
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&r));
    Ok(Pose::from_parts(Translation3::from(t), rot))
}

fn matrix3<'py>(py: Python<'py>, m: &Matrix3<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = (0..3)
        .map(|i| (0..3).map(|j| m[(i, j)]).collect())
        .collect();
    PyArray2::from_vec2(py, &rows).map_err(err)
}

/// A JSON-serialisable library value as Python objects (via `json.loads`).
fn to_py<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v).map_err(err)?;
    py.import("json")?.call_method1("loads", (text,))
}

/// A Python dict (or `None`) as a library type, through its serde form (`json.dumps`).
fn from_py<T: serde::de::DeserializeOwned>(
    py: Python<'_>,
    v: Option<&Bound<'_, PyAny>>,
    what: &str,
) -> PyResult<Option<T>> {
    let Some(v) = v.filter(|v| !v.is_none()) else {
        return Ok(None);
    };
    let text: String = py.import("json")?.call_method1("dumps", (v,))?.extract()?;
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|e| PyValueError::new_err(format!("invalid {what}: {e}")))
}

/// Runs `work` without the GIL on a worker thread while this thread checks for Python
/// signals every 20 ms. On Ctrl-C (`KeyboardInterrupt`) it raises the library's interrupt
/// flag ([`needlesteer_experiments::interrupt`]), waits for the work to stop at its next
/// unit (a trial of a sweep, a step of a trial), lowers the flag and raises.
fn interruptible<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    use needlesteer_experiments::interrupt;
    std::thread::scope(|scope| {
        let handle = scope.spawn(work);
        loop {
            let done = py.detach(|| {
                std::thread::sleep(std::time::Duration::from_millis(20));
                handle.is_finished()
            });
            if let Err(e) = py.check_signals() {
                interrupt::request();
                let _ = py.detach(|| handle.join());
                interrupt::clear();
                return Err(e);
            }
            if done {
                break;
            }
        }
        py.detach(|| handle.join())
            .map_err(|_| pyo3::exceptions::PyRuntimeError::new_err("needlesteer: a worker failed"))
    })
}

/// A tip frame as numpy arrays: the (3, 3) rotation and the (3,) position.
type Frame<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>);

/// `helix(twist, distance, radius=1.0) -> (R, p)`: the tip frame after inserting
/// `distance` at constant `twist` from the identity (eq. (5) with the errata), as a
/// (3, 3) rotation `R` (tip axes as columns) and a (3,) position `p`. Lengths in the unit
/// of `radius`, twist in rad per length unit.
#[pyfunction]
#[pyo3(signature = (twist, distance, radius = 1.0))]
fn helix<'py>(py: Python<'py>, twist: f64, distance: f64, radius: f64) -> PyResult<Frame<'py>> {
    needlesteer_math::non_negative("distance", distance).map_err(err)?;
    let h = Helix::new(radius, twist).map_err(err)?;
    let f = h.frame(distance);
    let r = f.rotation.to_rotation_matrix().into_inner();
    let p = f.translation.vector;
    Ok((
        matrix3(py, &r)?,
        PyArray1::from_vec(py, vec![p.x, p.y, p.z]),
    ))
}

/// An axis-aligned box (lengths in the needle's unit): the workspace bounds, or an
/// obstacle. `Box((xmin, ymin, zmin), (xmax, ymax, zmax))`.
#[pyclass(name = "Box", frozen, from_py_object)]
#[derive(Clone)]
struct PyBox {
    #[pyo3(get)]
    min: (f64, f64, f64),
    #[pyo3(get)]
    max: (f64, f64, f64),
}

#[pymethods]
impl PyBox {
    #[new]
    fn new(min: (f64, f64, f64), max: (f64, f64, f64)) -> Self {
        Self { min, max }
    }
    fn __repr__(&self) -> String {
        format!("Box({:?}, {:?})", self.min, self.max)
    }
}

/// A spherical obstacle: `Sphere((x, y, z), radius)`, in the needle's unit.
#[pyclass(name = "Sphere", frozen, from_py_object)]
#[derive(Clone)]
struct PySphere {
    #[pyo3(get)]
    center: (f64, f64, f64),
    #[pyo3(get)]
    radius: f64,
}

#[pymethods]
impl PySphere {
    #[new]
    fn new(center: (f64, f64, f64), radius: f64) -> Self {
        Self { center, radius }
    }
    fn __repr__(&self) -> String {
        format!("Sphere({:?}, {})", self.center, self.radius)
    }
}

/// A capsule obstacle (a vessel): the segment `a`–`b` swept by `radius`, in the
/// needle's unit. `Capsule((x1, y1, z1), (x2, y2, z2), radius)`.
#[pyclass(name = "Capsule", frozen, from_py_object)]
#[derive(Clone)]
struct PyCapsule {
    #[pyo3(get)]
    a: (f64, f64, f64),
    #[pyo3(get)]
    b: (f64, f64, f64),
    #[pyo3(get)]
    radius: f64,
}

#[pymethods]
impl PyCapsule {
    #[new]
    fn new(a: (f64, f64, f64), b: (f64, f64, f64), radius: f64) -> Self {
        Self { a, b, radius }
    }
    fn __repr__(&self) -> String {
        format!("Capsule({:?}, {:?}, {})", self.a, self.b, self.radius)
    }
}

fn p3(t: (f64, f64, f64)) -> Point3<f64> {
    Point3::new(t.0, t.1, t.2)
}

/// The workspace from the Python arguments: `workspace` a `Box` or `None` (all of
/// space), `obstacles` a sequence of `Sphere`, `Box` and `Capsule`.
fn workspace(
    bounds: Option<&Bound<'_, PyAny>>,
    obstacles: &[Bound<'_, PyAny>],
) -> PyResult<Workspace> {
    let mut ws = match bounds.filter(|b| !b.is_none()) {
        None => Workspace::unbounded(),
        Some(b) => {
            let b: PyBox = b.extract().map_err(|_| {
                PyValueError::new_err("workspace must be a needlesteer.Box or None")
            })?;
            Workspace::boxed(p3(b.min), p3(b.max)).map_err(err)?
        }
    };
    for o in obstacles {
        ws = if let Ok(s) = o.extract::<PySphere>() {
            ws.with_sphere(p3(s.center), s.radius).map_err(err)?
        } else if let Ok(b) = o.extract::<PyBox>() {
            ws.with_box(p3(b.min), p3(b.max)).map_err(err)?
        } else if let Ok(c) = o.extract::<PyCapsule>() {
            ws.with_capsule(p3(c.a), p3(c.b), c.radius).map_err(err)?
        } else {
            return Err(PyValueError::new_err(
                "an obstacle must be a needlesteer.Sphere, Box or Capsule",
            ));
        };
    }
    Ok(ws)
}

/// The controller options shared by `Controller` and `steer`, as their keyword
/// arguments give them (`None`: the paper's default scaled by `radius`, as in the CLI).
struct ConfigArgs {
    radius: f64,
    max_twist: Option<f64>,
    helices: usize,
    refresh: Option<f64>,
    epsilon: Option<f64>,
    maneuver: bool,
    refine: bool,
    full_refresh: bool,
    margin: f64,
    deadline_us: Option<f64>,
}

/// The controller configuration of `args`, validated.
fn config(args: ConfigArgs) -> PyResult<ControllerConfig> {
    let ConfigArgs {
        radius,
        max_twist,
        helices,
        refresh,
        epsilon,
        maneuver,
        refine,
        full_refresh,
        margin,
        deadline_us,
    } = args;
    needlesteer_math::positive("radius", radius).map_err(err)?;
    let mut c = ControllerConfig::for_radius(radius);
    if let Some(v) = max_twist {
        c.max_twist = v;
    }
    c.helices = helices;
    if let Some(v) = refresh {
        c.refresh = v;
    }
    if let Some(v) = epsilon {
        c.epsilon = v;
    }
    c.maneuver = maneuver;
    c.refine = refine;
    c.margin = margin;
    if full_refresh {
        c.step_policy = StepPolicy::FullRefresh;
    }
    c.deadline_us = deadline_us;
    c.validate().map_err(err)?;
    Ok(c)
}

/// One command for the robot: insert `insertion` (length units) while twisting at
/// `twist_rate` (rad per length unit), with the step's instrumentation.
#[pyclass(frozen)]
struct Command {
    /// Twist rate at the base, rad per length unit.
    #[pyo3(get)]
    twist_rate: f64,
    /// Insertion for this iteration, length units.
    #[pyo3(get)]
    insertion: f64,
    /// The current tip–target distance, length units.
    #[pyo3(get)]
    current_distance: f64,
    /// The best proposal's predicted closest distance, length units.
    #[pyo3(get)]
    predicted_distance: f64,
    /// The insertion at which it is predicted, length units.
    #[pyo3(get)]
    predicted_insertion: f64,
    /// `"helix"` or `"maneuver"`.
    #[pyo3(get)]
    proposal: &'static str,
    /// Branch-and-bound nodes searched.
    #[pyo3(get)]
    nodes: u64,
    /// Wall time of the step, µs.
    #[pyo3(get)]
    elapsed_us: f64,
    /// Whether the deadline cut the search short.
    #[pyo3(get)]
    cut_short: bool,
}

#[pymethods]
impl Command {
    fn __repr__(&self) -> String {
        format!(
            "Command(twist_rate={}, insertion={}, predicted_distance={})",
            self.twist_rate, self.insertion, self.predicted_distance
        )
    }
}

/// The controller has ended the trial: `termination` says why (`"converged"`,
/// `"blocked"`, `"stalled"`). It carries no command.
#[pyclass(frozen)]
struct Done {
    /// Why the controller stopped.
    #[pyo3(get)]
    termination: &'static str,
    /// The tip–target distance at the end, length units.
    #[pyo3(get)]
    current_distance: f64,
    /// The best predicted closest distance, length units.
    #[pyo3(get)]
    predicted_distance: f64,
    /// Branch-and-bound nodes searched in the final step.
    #[pyo3(get)]
    nodes: u64,
    /// Wall time of the final step, µs.
    #[pyo3(get)]
    elapsed_us: f64,
}

#[pymethods]
impl Done {
    fn __repr__(&self) -> String {
        format!("Done(termination={:?})", self.termination)
    }
}

/// The model-predictive helical controller (Section IV), the object a lab puts in its
/// robot loop: call `step(tip_pose, target)` at every image, execute the `Command` it
/// returns, stop when it returns `Done`. `None` options take the paper's default scaled
/// by `radius` (refresh `0.02 r`, ε `0.002 r`, maximum twist `10π / r`).
#[pyclass(unsendable)]
struct Controller {
    inner: RustController,
}

#[pymethods]
impl Controller {
    #[new]
    // The Python keyword signature is the argument list (PyO3 takes no struct of
    // keywords).
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (radius = 1.0, max_twist = None, helices = 100, refresh = None,
        epsilon = None, maneuver = true, refine = true, full_refresh = false,
        workspace = None, obstacles = Vec::new(), margin = 0.0, deadline_us = None))]
    fn new(
        radius: f64,
        max_twist: Option<f64>,
        helices: usize,
        refresh: Option<f64>,
        epsilon: Option<f64>,
        maneuver: bool,
        refine: bool,
        full_refresh: bool,
        workspace: Option<Bound<'_, PyAny>>,
        obstacles: Vec<Bound<'_, PyAny>>,
        margin: f64,
        deadline_us: Option<f64>,
    ) -> PyResult<Self> {
        let c = config(ConfigArgs {
            radius,
            max_twist,
            helices,
            refresh,
            epsilon,
            maneuver,
            refine,
            full_refresh,
            margin,
            deadline_us,
        })?;
        let ws = self::workspace(workspace.as_ref(), &obstacles)?;
        let inner = RustController::new(c).map_err(err)?.with_workspace(ws);
        Ok(Self { inner })
    }

    /// One iteration from the imaged tip pose ((4, 4) homogeneous, tip frame → world)
    /// and target ((3,), world frame): a `Command` to execute, or `Done`.
    fn step(
        &mut self,
        py: Python<'_>,
        tip_pose: PyReadonlyArray2<'_, f64>,
        target: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Py<PyAny>> {
        let estimate = Estimate {
            tip: pose(&tip_pose)?,
            target: point(&target, "target")?,
        };
        let step = self.inner.step(&estimate).map_err(err)?;
        let r = *step.report();
        let elapsed_us = r.elapsed_s * 1e6;
        Ok(match step {
            Step::Insert { command, .. } => Py::new(
                py,
                Command {
                    twist_rate: command.twist_rate,
                    insertion: command.insertion,
                    current_distance: r.current_distance,
                    predicted_distance: r.predicted_distance,
                    predicted_insertion: r.predicted_insertion,
                    proposal: match r.selected {
                        Selected::Maneuver { .. } => "maneuver",
                        _ => "helix",
                    },
                    nodes: r.stats.nodes,
                    elapsed_us,
                    cut_short: r.cut_short,
                },
            )?
            .into_any(),
            Step::Done { termination, .. } => Py::new(
                py,
                Done {
                    termination: termination.as_str(),
                    current_distance: r.current_distance,
                    predicted_distance: r.predicted_distance,
                    nodes: r.stats.nodes,
                    elapsed_us,
                },
            )?
            .into_any(),
        })
    }

    /// Forgets the previous selection, maneuver phase, stall watch and filters: ready
    /// for a new trial.
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// The configuration as a dict (the scenario file's `[controller]` keys).
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.inner.config())
    }
}

/// A finished rigid-tissue trial. `trace` is a dict of 1-D arrays `s, x, y, z, twist,
/// iteration` (a row at least every `0.005 r` of insertion; lengths in the needle's
/// unit, twist in rad per unit).
#[pyclass(frozen)]
struct TrialResult {
    /// Tip–target distance at the end, length units.
    #[pyo3(get)]
    final_error: f64,
    /// The same in % of the radius.
    #[pyo3(get)]
    final_error_pct_r: f64,
    /// Controller iterations.
    #[pyo3(get)]
    iterations: usize,
    /// Total insertion, length units.
    #[pyo3(get)]
    inserted_length: f64,
    /// How the trial ended (`"converged"`, `"stalled"`, `"length_limit"`, …).
    #[pyo3(get)]
    termination: &'static str,
    /// Branch-and-bound nodes over the trial.
    #[pyo3(get)]
    nodes: u64,
    /// Mean and largest controller step time, µs.
    #[pyo3(get)]
    mean_step_us: f64,
    #[pyo3(get)]
    max_step_us: f64,
    /// Whether the true tip left the workspace or entered an obstacle.
    #[pyo3(get)]
    collided: bool,
    /// Total base rotation `Σ |φ| d`, rad.
    #[pyo3(get)]
    rotation: f64,
    trace: Py<PyDict>,
}

#[pymethods]
impl TrialResult {
    /// The executed path: a dict of 1-D numpy arrays `s, x, y, z, twist, iteration`.
    #[getter]
    fn trace(&self, py: Python<'_>) -> Py<PyDict> {
        self.trace.clone_ref(py)
    }

    /// All fields as a dict (the trace as arrays).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("final_error", self.final_error)?;
        d.set_item("final_error_pct_r", self.final_error_pct_r)?;
        d.set_item("iterations", self.iterations)?;
        d.set_item("inserted_length", self.inserted_length)?;
        d.set_item("termination", self.termination)?;
        d.set_item("nodes", self.nodes)?;
        d.set_item("mean_step_us", self.mean_step_us)?;
        d.set_item("max_step_us", self.max_step_us)?;
        d.set_item("collided", self.collided)?;
        d.set_item("rotation", self.rotation)?;
        d.set_item("trace", self.trace.clone_ref(py))?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "TrialResult(final_error={}, iterations={}, termination={:?})",
            self.final_error, self.iterations, self.termination
        )
    }
}

/// `steer(target, radius=1.0, ..., perturbations=None, seed=0, trace=True)`: one
/// closed-loop rigid-tissue trial from the identity pose toward `target` ((3,), length
/// units), as `needlesteer steer` runs it. `perturbations` is a dict of the scenario
/// file's `[perturbations]` table (e.g. `{"target_noise": 0.02, "pose_noise":
/// {"position": 0.04, "orientation_deg": 2.0}}`, lengths in the needle's unit); `seed` is
/// the master seed of the trial's random generator. `controller` is `"helical-mpc"`
/// (default), `"helical-mpc-paper"`, `"helical-mpc-robust"`, `"sliding-mode"` or
/// `"duty-cycling"`: a baseline runs under the same limits (`max_twist`, `refresh`,
/// `epsilon`) and ignores the workspace, which still measures its collisions.
#[pyfunction]
// The Python keyword signature is the argument list (PyO3 takes no struct of keywords).
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (target, radius = 1.0, max_twist = None, helices = 100, refresh = None,
    epsilon = None, maneuver = true, refine = true, full_refresh = false, workspace = None,
    obstacles = Vec::new(), margin = 0.0, deadline_us = None, perturbations = None, seed = 0,
    trace = true, controller = "helical-mpc"))]
fn steer(
    py: Python<'_>,
    target: PyReadonlyArray1<'_, f64>,
    radius: f64,
    max_twist: Option<f64>,
    helices: usize,
    refresh: Option<f64>,
    epsilon: Option<f64>,
    maneuver: bool,
    refine: bool,
    full_refresh: bool,
    workspace: Option<Bound<'_, PyAny>>,
    obstacles: Vec<Bound<'_, PyAny>>,
    margin: f64,
    deadline_us: Option<f64>,
    perturbations: Option<Bound<'_, PyAny>>,
    seed: u64,
    trace: bool,
    controller: &str,
) -> PyResult<TrialResult> {
    let kind: ControllerKind = serde_json::from_value(serde_json::Value::from(controller))
        .map_err(|_| {
            PyValueError::new_err(format!(
                "invalid controller {controller:?}: expected one of helical-mpc, \
                 helical-mpc-paper, helical-mpc-robust, sliding-mode, duty-cycling"
            ))
        })?;
    let cfg = config(ConfigArgs {
        radius,
        max_twist,
        helices,
        refresh,
        epsilon,
        maneuver,
        refine,
        full_refresh,
        margin,
        deadline_us,
    })?;
    let ws = self::workspace(workspace.as_ref(), &obstacles)?;
    let perturbations: Perturbations =
        from_py(py, perturbations.as_ref(), "perturbations")?.unwrap_or_default();
    let target = point(&target, "target")?;
    let mut limits = TrialConfig::for_radius(radius);
    limits.record_trace = trace;
    let trial = Trial::new(radius)
        .controller(cfg.clone())
        .workspace(ws.clone())
        .perturbations(perturbations)
        .seed(seed, 0)
        .limits(limits);
    let r = py
        .detach(|| -> Result<_, String> {
            let mut policy = kind
                .policy(&cfg, Default::default(), &ws)
                .map_err(|e| e.to_string())?;
            trial
                .run_policy(policy.as_mut(), target, &mut needlesteer_sim::Unobserved)
                .map_err(|e| e.to_string())
        })
        .map_err(err)?;
    let col = |f: &dyn Fn(&needlesteer_sim::TraceRow) -> f64| -> Vec<f64> {
        r.trace.iter().map(f).collect()
    };
    let d = PyDict::new(py);
    d.set_item("s", PyArray1::from_vec(py, col(&|t| t.s)))?;
    d.set_item("x", PyArray1::from_vec(py, col(&|t| t.x)))?;
    d.set_item("y", PyArray1::from_vec(py, col(&|t| t.y)))?;
    d.set_item("z", PyArray1::from_vec(py, col(&|t| t.z)))?;
    d.set_item("twist", PyArray1::from_vec(py, col(&|t| t.twist)))?;
    let it: Vec<u64> = r.trace.iter().map(|t| t.iteration as u64).collect();
    d.set_item("iteration", PyArray1::from_vec(py, it))?;
    let n = r.step_times_s.len().max(1) as f64;
    Ok(TrialResult {
        final_error: r.final_error,
        final_error_pct_r: 100.0 * r.final_error / radius,
        iterations: r.iterations,
        inserted_length: r.inserted_length,
        termination: r.termination.as_str(),
        nodes: r.step_nodes.iter().sum(),
        mean_step_us: r.step_times_s.iter().sum::<f64>() / n * 1e6,
        max_step_us: r.step_times_s.iter().cloned().fold(0.0, f64::max) * 1e6,
        collided: r.collided,
        rotation: r.rotation,
        trace: d.unbind(),
    })
}

/// `run_scenario(path, grid=None, threads=None) -> dict`: every trial of a scenario
/// file, as `needlesteer run --json` (the same row fields: `mean_pct_r`, `std_pct_r`,
/// `terminations`, …), plus `"trials"`: a dict of 1-D arrays `index, x, y, z,
/// final_error, iterations, inserted_length` (length units) and a list `termination`.
/// `grid` overrides the file's grid, `threads` the thread count (results do not depend
/// on it).
#[pyfunction]
#[pyo3(signature = (path, grid = None, threads = None))]
fn run_scenario<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    grid: Option<usize>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let source = path.display().to_string();
    let text = std::fs::read_to_string(&path)
        .map_err(|e| PyValueError::new_err(format!("cannot read scenario '{source}': {e}")))?;
    let scenario = Scenario::parse(&text, &source, grid).map_err(err)?;
    let run = || {
        paper::run(
            paper::RunHeader {
                experiment: paper::Study::SCENARIO,
                grid,
                seed: None,
                shard: None,
            },
            std::slice::from_ref(&scenario),
            vec![text.clone()],
            vec![source.clone()],
            &|| {},
        )
    };
    let partial = interruptible(py, || match threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| e.to_string())
            .and_then(|p| p.install(run).map_err(|e| e.to_string())),
        None => run().map_err(|e| e.to_string()),
    })?
    .map_err(|e| {
        if e == "interrupted" {
            PyKeyboardInterrupt::new_err(e)
        } else {
            PyValueError::new_err(e)
        }
    })?;
    let rows = paper::rows(&partial).map_err(err)?;
    let row = to_py(py, &rows[0])?;
    let records = &partial.records[0];
    let trials = PyDict::new(py);
    let f = |g: &dyn Fn(&needlesteer_experiments::TrialRecord) -> f64| -> Vec<f64> {
        records.iter().map(g).collect()
    };
    let idx: Vec<u64> = records.iter().map(|r| r.index as u64).collect();
    trials.set_item("index", PyArray1::from_vec(py, idx))?;
    trials.set_item("x", PyArray1::from_vec(py, f(&|r| r.x)))?;
    trials.set_item("y", PyArray1::from_vec(py, f(&|r| r.y)))?;
    trials.set_item("z", PyArray1::from_vec(py, f(&|r| r.z)))?;
    trials.set_item("final_error", PyArray1::from_vec(py, f(&|r| r.final_error)))?;
    let its: Vec<u64> = records.iter().map(|r| r.iterations as u64).collect();
    trials.set_item("iterations", PyArray1::from_vec(py, its))?;
    trials.set_item(
        "inserted_length",
        PyArray1::from_vec(py, f(&|r| r.inserted_length)),
    )?;
    let terms: Vec<&str> = records.iter().map(|r| r.termination.as_str()).collect();
    trials.set_item("termination", terms)?;
    row.set_item("trials", trials)?;
    Ok(row)
}

/// `tissue_trial(scene="fig8", mode="closed", cells=None) -> dict`: one
/// deformable-tissue trial (Section VII) of a built-in scene (`"fig8"`, `"fig1"`,
/// `"fig8-imaging"`) or a scene file (its path), in closed or open loop, as
/// `needlesteer tissue --json`: the same fields (millimetres, seconds, newtons), plus
/// `"trace"`, a dict of 1-D arrays at every refresh (`inserted_mm`, `tip_x_mm`, …,
/// `distance_mm`, `twist_rad_per_m`, `tip_force_n`, `friction_n`), and `"needle"`, the
/// final needle polyline as an (n, 3) array in metres (world frame of the tissue cube).
/// `cells` overrides the mesh resolution (hexes per side; the scenes' default 12 gives
/// 2197 nodes and takes about 5 s, 8 gives 729 nodes and about 1.2 s), `step_threads`
/// the threads per step (`"auto"`, `"one"` or `"two"`, the scene's `[tissue]
/// step_threads`; the same results either way).
#[pyfunction]
#[pyo3(signature = (scene = "fig8", mode = "closed", cells = None, step_threads = None))]
fn tissue_trial<'py>(
    py: Python<'py>,
    scene: &str,
    mode: &str,
    cells: Option<usize>,
    step_threads: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut s = if scene.ends_with(".toml") {
        let text = std::fs::read_to_string(scene)
            .map_err(|e| PyValueError::new_err(format!("cannot read scene '{scene}': {e}")))?;
        Scene::parse(&text, scene).map_err(err)?
    } else {
        Scene::builtin(scene).map_err(err)?
    };
    if let Some(c) = cells {
        s.cells = c;
    }
    if let Some(t) = step_threads {
        s.step_threads = variant::<StepThreads>("step_threads", t)?;
    }
    let mode = variant::<Mode>("mode", mode)?;
    let out = interruptible(py, || run_trial_fem(&s, mode, None, &mut Quiet))?.map_err(err)?;
    let d = to_py(py, &out)?;
    let trace = PyDict::new(py);
    macro_rules! column {
        ($($f:ident),*) => {$(
            trace.set_item(stringify!($f), PyArray1::from_vec(py, out.trace.iter().map(|t| t.$f).collect::<Vec<f64>>()))?;
        )*};
    }
    column!(
        inserted_mm,
        tip_x_mm,
        tip_y_mm,
        tip_z_mm,
        target_x_mm,
        target_y_mm,
        target_z_mm,
        distance_mm,
        twist_rad_per_m,
        tip_force_n,
        friction_n
    );
    d.set_item("trace", trace)?;
    let rows: Vec<Vec<f64>> = out.needle.iter().map(|p| vec![p.x, p.y, p.z]).collect();
    let needle = if rows.is_empty() {
        PyArray2::zeros(py, [0, 3], false)
    } else {
        PyArray2::from_vec2(py, &rows).map_err(err)?
    };
    d.set_item("needle", needle)?;
    Ok(d)
}

/// needlesteer: closed-loop steering of bevel-tip flexible needles along helical
/// paths (Hauser et al., RSS 2009), the Rust library from Python.
/// `baselines(grid=6, seed=None, tissue=False) -> dict`: the controllers side by side,
/// as `needlesteer experiment baselines --json`: `{"rows": [...]}`, one row per
/// controller and condition (errors `mean_pct_r`, … for rigid rows, `mean_mm`, … for
/// the FEM scenes, which `tissue=True` adds). Releases the GIL; Ctrl-C raises
/// KeyboardInterrupt.
#[pyfunction]
#[pyo3(signature = (grid = 6, seed = None, tissue = false))]
fn baselines(
    py: Python<'_>,
    grid: usize,
    seed: Option<u64>,
    tissue: bool,
) -> PyResult<Bound<'_, PyAny>> {
    use needlesteer_experiments::baselines::{self, BaselineOptions, Condition};
    let options = BaselineOptions {
        grid,
        seed,
        conditions: Condition::ALL
            .into_iter()
            .filter(|c| tissue || !c.is_tissue())
            .collect(),
    };
    let table = interruptible(py, || {
        baselines::run(&options, &needlesteer_experiments::Silent)
    })?
    .map_err(err)?;
    to_py(py, &table)
}

#[pymodule]
#[pyo3(name = "needlesteer")]
fn needlesteer_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(helix, m)?)?;
    m.add_function(wrap_pyfunction!(steer, m)?)?;
    m.add_function(wrap_pyfunction!(run_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(tissue_trial, m)?)?;
    m.add_function(wrap_pyfunction!(baselines, m)?)?;
    m.add_class::<Controller>()?;
    m.add_class::<Command>()?;
    m.add_class::<Done>()?;
    m.add_class::<TrialResult>()?;
    m.add_class::<PyBox>()?;
    m.add_class::<PySphere>()?;
    m.add_class::<PyCapsule>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
