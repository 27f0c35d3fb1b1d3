"""
libmsk: OpenSim models, kinematics, muscle paths, IK, ID, static optimisation, EMG
"""
from __future__ import annotations
import numpy
import typing
__all__: list[str] = ['Coordinate', 'GripModel', 'MarkerTable', 'Model', 'MuscleGeometry', 'ParseError', 'Table', 'ToolResult', 'TrialAnalysis', 'body_transforms', 'butterworth', 'calibrate_grip', 'evaluate_intent_model', 'filtfilt', 'fit_grip_model', 'gaussian_smooth', 'grip_errors', 'infer_trial_intent', 'intensity_range', 'inverse_dynamics', 'inverse_kinematics', 'lengths_and_moment_arms', 'linear_envelope', 'marker_positions', 'mean_frequency', 'one_way_anova', 'peak_frequency', 'pearson', 'pool_grip_calibrations', 'read_fitts_trial', 'read_grip_model', 'read_mot', 'read_sto', 'read_trc', 'real_dft', 'real_dft_frequencies', 'rectify', 'run_apply_grip', 'run_emg_fatigue', 'run_emg_process', 'run_id', 'run_ik', 'run_muscle_analysis', 'run_scale', 'run_so', 'run_trial', 'simulate_grip_session', 'simulate_trial', 'sliding_rms', 'spearman', 'split_evenly', 'static_optimization', 'thesis_arm', 'train_intent_model', 'trim_ends', 'welch_psd', 'windowed_gaussian_smooth', 'write_sto', 'write_trc']
class ParseError(ValueError):
    pass
class Table:
    """
    A time series as OpenSim stores it (.sto, .mot): time, named columns, header metadata.
    """
    def __init__(self, labels: list[str], time: numpy.ndarray, values: numpy.ndarray, name: str = '', in_degrees: bool = False) -> None:
        """
        A table from column labels, a time vector (frames) and values (frames × labels).
        """
    def __repr__(self) -> str:
        ...
    def column(self, label: str) -> numpy.ndarray:
        """
        One column's values by label (ValueError listing the labels when absent).
        """
    def to_pandas(self):
        """
        The table as a pandas DataFrame indexed by time (needs pandas).
        """
    @property
    def in_degrees(self) -> bool:
        """
        Whether the file's angles are in degrees (no reader converts).
        """
    @in_degrees.setter
    def in_degrees(self, arg0: bool) -> None:
        ...
    @property
    def labels(self) -> list[str]:
        """
        Column labels, time excluded (as many as the columns; a Table of another shape is a new Table).
        """
    @labels.setter
    def labels(self, arg1: list[str]) -> None:
        ...
    @property
    def metadata(self) -> list[tuple[str, str]]:
        """
        key=value header lines other than nRows, nColumns and inDegrees.
        """
    @metadata.setter
    def metadata(self, arg0: list[tuple[str, str]]) -> None:
        ...
    @property
    def name(self) -> str:
        """
        The first header line (e.g. 'Coordinates').
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def num_frames(self) -> int:
        ...
    @property
    def time(self) -> numpy.ndarray:
        """
        Time of each frame, s (a copy).
        """
    @time.setter
    def time(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def values(self) -> numpy.ndarray:
        """
        Frames × columns (a copy).
        """
    @values.setter
    def values(self, arg1: numpy.ndarray) -> None:
        ...
class MarkerTable:
    """
    Marker trajectories of a .trc file: positions in the file's unit, NaN where missing.
    """
    marker_names: list[str]
    def __repr__(self) -> str:
        ...
    def convert_units(self, to: str) -> None:
        """
        Rescales the positions to 'mm', 'cm' or 'm'.
        """
    def marker(self, name: str) -> numpy.ndarray:
        """
        One marker's positions, frames × 3.
        """
    @property
    def data_rate(self) -> float:
        """
        Hz
        """
    @data_rate.setter
    def data_rate(self, arg0: float) -> None:
        ...
    @property
    def num_frames(self) -> int:
        ...
    @property
    def positions(self) -> numpy.ndarray:
        """
        Frames × (3 · markers), marker k in columns 3k..3k+2 (a copy).
        """
    @positions.setter
    def positions(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def time(self) -> numpy.ndarray:
        """
        s (a copy)
        """
    @time.setter
    def time(self, arg1: numpy.ndarray) -> None:
        ...
    @property
    def units(self) -> str:
        """
        'mm', 'cm' or 'm' (setting it relabels, see convert_units).
        """
    @units.setter
    def units(self, arg1: str) -> None:
        ...
class Coordinate:
    """
    One generalized coordinate of a model (rad or m).
    """
    def __repr__(self) -> str:
        ...
    @property
    def clamped(self) -> bool:
        ...
    @property
    def coupled(self) -> bool:
        """
        Whether a coupler constraint derives it.
        """
    @property
    def default_value(self) -> float:
        ...
    @property
    def locked(self) -> bool:
        ...
    @property
    def motion_type(self) -> str:
        """
        OpenSim's name: 'Rotational', 'Translational' or 'Coupled'
        """
    @property
    def name(self) -> str:
        ...
    @property
    def range(self) -> tuple:
        ...
class Model:
    """
    An OpenSim model (.osim), read once and not changed afterwards.
    """
    @staticmethod
    def load(path: str) -> Model:
        """
        Reads an OpenSim 4.x (or 3.x) .osim file; msk.ParseError names the file and line of what is wrong.
        """
    def __repr__(self) -> str:
        ...
    def coordinates_from(self, table: Table) -> numpy.ndarray:
        """
        Poses (frames × coordinates, rad and m) from a motion Table: columns matched by name or OpenSim 4 path, degrees converted, absent coordinates at their default, couplers applied.
        """
    def default_coordinates(self) -> numpy.ndarray:
        """
        Every coordinate at its default, couplers applied (rad, m).
        """
    def info(self, source: str = '') -> str:
        """
        The report `msk-model info` prints: coordinates, bodies, muscles, markers, what the reader skipped.
        """
    def lock(self, values: dict[str, float]) -> Model:
        """
        A copy with each named coordinate locked at its value (rad or m): it leaves IK and SO.
        """
    def remove_muscles(self, remove: list[str] | None = None, keep: list[str] | None = None) -> Model:
        """
        A copy without the named muscles (or with only those in keep).
        """
    def scale(self, factors: dict[str, typing.Any], preserve_mass_distribution: bool = False, mass: float = -1.0) -> Model:
        """
        A copy scaled by OpenSim's rules (docs/scaling.md): factors {body: s or (sx, sy, sz)}; mass > 0 rescales the total mass to it.
        """
    def set_mass(self, body: str, mass: float, mass_center: numpy.ndarray, inertia: numpy.ndarray) -> Model:
        """
        A copy with one body's mass (kg), mass centre (m, in the body) and inertia about it (3 × 3, kg m²) replaced.
        """
    def table_from(self, time: numpy.ndarray, poses: numpy.ndarray, in_degrees: bool = True) -> Table:
        """
        A motion Table (.mot layout) from time and poses (frames × coordinates).
        """
    def weld(self, joints: list[str]) -> Model:
        """
        A copy with the named joints welded at their coordinates' defaults (their coordinates removed).
        """
    def write(self, path: str) -> None:
        """
        Writes the model as an OpenSim 4.x document (atomically).
        """
    @property
    def body_names(self) -> list[str]:
        """
        Ground first, then the bodies in the order body_transforms returns them.
        """
    @property
    def coordinate_names(self) -> list[str]:
        ...
    @property
    def coordinates(self) -> list[Coordinate]:
        ...
    @property
    def independent_coordinates(self) -> list[str]:
        """
        Coordinates neither locked nor coupler-dependent: what IK solves and moment arms are taken about by default.
        """
    @property
    def marker_names(self) -> list[str]:
        ...
    @property
    def muscle_names(self) -> list[str]:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def num_coordinates(self) -> int:
        ...
    @property
    def warnings(self) -> list[str]:
        """
        Elements the reader skipped.
        """
class MuscleGeometry:
    """
    Lengths and moment arms of chosen muscles about chosen coordinates, keeping its workspace between calls (what a loop over single poses wants; lengths_and_moment_arms makes one per call).
    """
    def __init__(self, model: Model, coordinates: list[str] | None = None, muscles: list[str] | None = None, paths: str = 'opensim') -> None:
        ...
    def lengths_and_moment_arms(self, poses: numpy.ndarray) -> tuple:
        """
        As msk.lengths_and_moment_arms, for this object's muscles and coordinates.
        """
class ToolResult:
    """
    What a tool computed: its outputs by path, in memory, and a summary.
    """
    def __repr__(self) -> str:
        ...
    def write(self) -> None:
        """
        Writes every output together (all files appear, or none does), creating their folders.
        """
    @property
    def failed(self) -> int:
        """
        Frames that did not converge or could not be solved.
        """
    @property
    def failure(self) -> str:
        ...
    @property
    def frames(self) -> int:
        ...
    @property
    def model(self) -> Model:
        """
        run_scale: the final model (after marker placement when it applied); else None.
        """
    @property
    def ms_per_frame(self) -> float:
        ...
    @property
    def outputs(self) -> dict:
        """
        Output path → Table (or the document's text, for models and marker or scale sets), in the order listed.
        """
    @property
    def summary(self) -> str:
        ...
    @property
    def warnings(self) -> list[str]:
        ...
class GripModel:
    """
    Woods–Bigland-Ritchie two-slope grip model: normalised force from normalised FDP activation.
    """
    knee_activation: float
    knee_force: float
    slope_high: float
    slope_low: float
    def __init__(self, knee_force: float = 0.3, knee_activation: float = 0.5, slope_low: float = 1.0, slope_high: float = 1.0) -> None:
        ...
    def activation(self, force: float) -> float:
        """
        The inverse, clamped to [0, 1].
        """
    def force(self, activation: float) -> float:
        ...
class TrialAnalysis:
    """
    What msk-trial computes for one trial: its tables, the report and its checks.
    """
    def write(self, folder: str) -> str:
        """
        Writes what msk-trial writes into `folder` (all files or none); returns the report's path.
        """
    @property
    def activations(self) -> Table:
        """
        static optimisation
        """
    @property
    def checks(self) -> list[tuple[bool, str]]:
        """
        (passed, what) per acceptance check
        """
    @property
    def coordinates(self) -> Table:
        """
        IK, degrees
        """
    @property
    def emg_envelopes(self) -> Table:
        """
        empty without EMG
        """
    @property
    def generalized_forces(self) -> Table:
        ...
    @property
    def hand_body(self) -> str:
        ...
    @property
    def hand_load(self) -> Table:
        ...
    @property
    def ik_failed(self) -> int:
        ...
    @property
    def intent(self) -> Table:
        """
        empty without an intent model
        """
    @property
    def report(self) -> str:
        """
        Markdown
        """
    @property
    def so_failed(self) -> int:
        ...
def body_transforms(model: Model, poses: numpy.ndarray, apply_couplers: bool = True) -> numpy.ndarray:
    """
    Each body's pose in ground at each pose: frames × bodies × 4 × 4 homogeneous transforms (Model.body_names order, ground first).
    """
def butterworth(order: int, band: str, fs: float, cutoff_low: float, cutoff_high: float = 0.0) -> tuple:
    """
    Butterworth design (b, a) as scipy.signal.butter(order, ..., fs=fs) gives it.
    """
def calibrate_grip(manifest: str, output: str = '', outlier_sd: float = 3.0, range_top: str = 'hold') -> dict:
    """
    msk-emg session: a grip calibration session (session.json) end to end; writes what the tool writes into `output` when given. Trials that cannot be used are listed with their problem, not raised.
    """
def evaluate_intent_model(model: str, trials: list[str], fractions: list[float] = [0.1, 0.2, 0.3, 0.5], output: str = '') -> dict:
    """
    phri-mp eval: a pHRIP model over test trials (manifests), RMSE and DTW per method and observed fraction; the CSV and Markdown phri-mp eval writes, written into `output` when given.
    """
def filtfilt(b: numpy.ndarray, a: numpy.ndarray, x: numpy.ndarray, pad: int = -1) -> numpy.ndarray:
    """
    Zero-phase filtering with odd padding (scipy.signal.filtfilt's default).
    """
def fit_grip_model(participant: numpy.ndarray, activation: numpy.ndarray, force: numpy.ndarray, knee_force: float = 0.3, outlier_sd: float = 3.0, remove_outliers: bool = True) -> dict:
    """
    Fits the grip model (msk-emg fit-grip) with outlier rejection of participants.
    """
def gaussian_smooth(x: numpy.ndarray, sigma: float, truncate: float = 4.0) -> numpy.ndarray:
    """
    scipy.ndimage.gaussian_filter1d's smoothing (sigma in samples, reflected ends).
    """
def grip_errors(model: GripModel, participant: numpy.ndarray, activation: numpy.ndarray, force: numpy.ndarray) -> list:
    """
    RMSE of the model per participant.
    """
def infer_trial_intent(model: str, trial: str, fraction: float = 0.3, method: str = 'force') -> dict:
    """
    phri-mp infer: the model sees the first `fraction` of the trial's movement and generates the rest: `trajectory` in the model's positions (grip point, or joint angles for a joint-space model), `path` its grip point in the robot's world; scored against the trial's own continuation (m) unless all of it was observed. method: force, trajectory or force-trajectory.
    """
def intensity_range(trials: list[tuple[numpy.ndarray, numpy.ndarray, numpy.ndarray]], rest_from: float = 0.5, rest_to: float = 3.0) -> tuple:
    """
    msk-emg process's range normalisation: (min, max) over a participant's trials, each (window start s, window end s, RMS); the minimum from the relaxed hold [rest_from, rest_to], the maximum over everything. Normalise as (x − min)/(max − min).
    """
def inverse_dynamics(model: Model, time: numpy.ndarray, poses: numpy.ndarray, lowpass: float = -1.0, external_loads: str = '', limit_forces: bool = True, progress: typing.Any = None) -> numpy.ndarray:
    """
    Generalized forces (frames × coordinates) along poses (frames × coordinates, rad/m) at `time`: coordinates smoothed and differentiated as OpenSim's InverseDynamicsTool does (lowpass Hz, negative: none), external_loads an OpenSim ExternalLoads file, the model's coordinate limit forces included unless limit_forces is False.
    """
def inverse_kinematics(model: Model, markers: MarkerTable, weights: dict[str, float] = {}, q_start: numpy.ndarray | None = None, max_iterations: int = 100, progress: typing.Any = None) -> dict:
    """
    Marker IK on a MarkerTable in memory: every model marker the table has, weight 1 unless `weights` says (0 leaves one out); each frame warm-started from the last, the first searched from several starts unless q_start is given. Returns a dict: time, q (frames × coordinates, rad/m), errors (frames × error_labels, with a status column), failed.
    """
def lengths_and_moment_arms(model: Model, poses: numpy.ndarray, coordinates: list[str] | None = None, muscles: list[str] | None = None, paths: str = 'opensim') -> tuple:
    """
    Muscle-tendon lengths (frames × muscles, m) and moment arms −dL/dq (frames × muscles × coordinates, m) — analytic where no wrap is active, central differences elsewhere (docs/moment_arms.md). coordinates: default the independent ones; paths: 'opensim' (the lengths OpenSim 4.6 reports), 'opensim-path' or 'shortest'. Couplers are applied to each pose first.
    """
def linear_envelope(x: numpy.ndarray, fs: float, order: int = 4, cutoff_hz: float = 4.0) -> numpy.ndarray:
    """
    The linear envelope: a zero-phase Butterworth low-pass (order, cutoff) of the rectified signal sampled at fs Hz.
    """
def marker_positions(model: Model, poses: numpy.ndarray, apply_couplers: bool = True) -> numpy.ndarray:
    """
    Model markers in ground at each pose: frames × markers × 3, m (Model.marker_names order).
    """
def mean_frequency(f: numpy.ndarray, S: numpy.ndarray) -> float:
    """
    Σ f S / Σ S of a spectrum.
    """
def one_way_anova(groups: list[numpy.ndarray]) -> dict:
    """
    One-way ANOVA of two or more groups.
    """
def peak_frequency(f: numpy.ndarray, S: numpy.ndarray) -> float:
    """
    The frequency of a spectrum's maximum.
    """
def pearson(x: numpy.ndarray, y: numpy.ndarray) -> tuple:
    """
    Pearson's r and its two-sided p.
    """
def pool_grip_calibrations(sessions: list[str], output: str = '', outlier_sd: float = 3.0) -> dict:
    """
    msk-emg cohort: the participants' calibrations (folders calibrate_grip wrote) pooled: cohort grip model, exercise RMSE, FDP-vs-EDC ANOVA, Table 5.4 and the fatigue ANOVA; writes what the tool writes into `output` when given.
    """
def read_fitts_trial(manifest: str) -> dict:
    """
    phri-assess fitts --manifests, one trial: the participant, D and W (m) from the manifest's conditions, and the movement (robot clock, the grip point faster than 2.5 cm/s); fit them with phri.fit_fitts_law.
    """
def read_grip_model(path: str) -> GripModel:
    """
    Reads a grip model (JSON, as msk-emg fit-grip writes it).
    """
def read_mot(path: str) -> Table:
    """
    Reads an OpenSim Motion file (.mot); the same reader as read_sto.
    """
def read_sto(path: str) -> Table:
    """
    Reads an OpenSim Storage or Motion file (.sto, .mot) into a Table.
    """
def read_trc(path: str) -> MarkerTable:
    """
    Reads a .trc marker file.
    """
def real_dft(x: numpy.ndarray) -> numpy.ndarray:
    """
    The DFT of a real signal, bins 0…n/2 (numpy.fft.rfft's).
    """
def real_dft_frequencies(n: int, fs: float) -> numpy.ndarray:
    """
    Their frequencies, Hz (numpy.fft.rfftfreq's).
    """
def rectify(x: numpy.ndarray) -> numpy.ndarray:
    """
    |x|
    """
def run_apply_grip(model: str, force: str, force_range: list[float], output: str, channels: list[str] = [], muscles: list[str] = ['FDPL', 'FDPR', 'FDPM', 'FDPI', 'EDCL', 'EDCR', 'EDCM', 'EDCI']) -> ToolResult:
    """
    msk-emg apply-grip: a grip-force trace through the grip model into the FDP/EDC activation table (msk-so --fix-activations).
    """
def run_emg_fatigue(emg: list[str], output: str, channels: list[str] = [], segment: int = 256, overlap: int = 128, parts: int = 3, smooth_sigma: float = 8.0, smooth_window: int = 40) -> ToolResult:
    """
    msk-emg fatigue: Welch PSD and FFT per part of each recording, mean and peak frequencies, first-vs-last ANOVA; CSV documents in memory.
    """
def run_emg_process(emg: list[str], output: str, channels: list[str] = [], order: int = 4, cutoff: float = 4.0, trim: float = 0.5, rms_window: float = 0.25, rms_hop: float = 0.05, rest_from: float = 0.5, rest_to: float = 3.0) -> ToolResult:
    """
    msk-emg process: per recording the rectified signal, envelope (full and trimmed), sliding RMS, and the range normalisation over them; the CSV documents in memory (ToolResult.outputs), written by .write().
    """
def run_id(model: str = '', coordinates: str = '', output: str = '', setup: str = '', external_loads: str = '', lowpass: float | None = None, time_range: list[float] | None = None, exclude_forces: list[str] | None = None, limit_forces: bool = True, exact_coupled_rotations: bool = False, progress: typing.Any = None) -> ToolResult:
    """
    msk-id: OpenSim's InverseDynamicsTool. lowpass: Hz (negative: none). Output: generalized forces (.sto).
    """
def run_ik(model: str = '', markers: str = '', output: str = '', setup: str = '', weights: dict[str, float] = {}, lock: dict[str, float] = {}, time_range: list[float] | None = None, max_iterations: int = 100, errors: str = '', coordinates: str = '', progress: typing.Any = None) -> ToolResult:
    """
    msk-ik: OpenSim's InverseKinematicsTool. weights {marker: w} (0 leaves one out), lock {coordinate: value} (degrees for rotations), coordinates: the file from_file coordinate tasks follow (default: the setup's coordinate_file). Outputs: the motion (.mot, degrees) and the per-frame marker errors with a status column.
    """
def run_muscle_analysis(model: str = '', coordinates: str = '', output: str = '', muscles: list[str] = [], activation: float | None = None, opensim_moment_arms: bool = False, paths: str = 'opensim', progress: typing.Any = None) -> ToolResult:
    """
    msk-ma: OpenSim's MuscleAnalysis — lengths and moment arms (and, with activation, the fibre-tendon equilibrium).
    """
def run_scale(setup: str, output: str = '', scaled_model: str = '', results_dir: str = '', marker_placement_only: bool = False, progress: typing.Any = None) -> ToolResult:
    """
    msk-scale: OpenSim's ScaleTool (GenericModelMaker, ModelScaler, MarkerPlacer) from its setup file.
    """
def run_so(model: str = '', coordinates: str = '', output: str = '', setup: str = '', external_loads: str = '', fix_activations: str = '', objective: str | None = None, force_model: str | None = None, exponent: float | None = None, lowpass: float | None = None, every: int | None = None, time_range: list[float] | None = None, force_set: list[str] | None = None, reserves: dict[str, float] = {}, skip_below: float = 0.1, limit_forces: bool = True, progress: typing.Any = None) -> ToolResult:
    """
    msk-so: OpenSim's StaticOptimization. objective 'torque' or 'opensim'; force_model 'flv' or 'ideal'; reserves {coordinate: optimal force}; fix_activations: a .sto of activations to hold. Outputs (in the folder `output`): activations, forces, status.
    """
def run_trial(manifest: str, lowpass: str = '2', free_thorax: bool = False, handle_constraint: bool = True, handle_weight: float = 100.0, intent_model: str = '', intent_method: str = 'force', intent_fraction: float = 0.3, grip_calibration: str = '', grip_source: str = 'emg') -> TrialAnalysis:
    """
    msk-trial: robot FK → handle → hand load, IK with the handle constraint, ID, FDP/EDC per frame from the participant's grip calibration (grip_model.json from calibrate_grip; grip_source emg or force), SO with them held, EMG, intent (docs/coupled_trial.md).
    """
def simulate_grip_session(output: str, participant: str = 'P01', seed: int = 1, fatigue: float = 0.0, outliers: int = 0, duration: float = 9.0, cue: float = 3.0, hold: float = 5.0) -> int:
    """
    phri-sim grip-session: a grip calibration session with known truth (12 isometric, 6 exercise trials) written to `output` (session.json, the trials' sEMG and grip force, truth.json); returns the number of trials.
    """
def simulate_trial(model: str, robot: str, handle: str, output: str, distance: float = 0.18, width: float = 0.0375, direction: float = 90.0, marker_noise: float = 0.001, grip: float = 0.33, admittance_gain: float = 0.04, fitts_a: float = 0.894, fitts_b: float = 0.155, home: list[float] = [0.0, -0.9, 0.0, 1.8, 0.0, 0.6, 0.0], seed: int = 1, firm_grip: bool = False, arm_model: str = 'thesis', participant: str = '', elevation: float = 0.0) -> str:
    """
    phri-sim: simulates a coupled arm/robot Fitts reach with known truth and writes it (trial.json and its data files) into `output`; participant: a truth.json from simulate_grip_session (the FDP/EDC sEMG and grip force on that participant); elevation: the reach's angle above the horizontal plane, deg. Returns the one-line summary.
    """
def sliding_rms(x: numpy.ndarray, window: int, hop: int) -> tuple:
    """
    (first sample of each window, its RMS) over windows of `window` samples every `hop`.
    """
def spearman(x: numpy.ndarray, y: numpy.ndarray) -> tuple:
    """
    Spearman's ρ and its two-sided p.
    """
def split_evenly(n: int, parts: int) -> tuple:
    """
    msk-emg fatigue's parts of a trial: (start, length) of `parts` near-equal runs of n samples.
    """
def static_optimization(model: Model, time: numpy.ndarray, poses: numpy.ndarray, lowpass: float = -1.0, external_loads: str = '', objective: str = 'torque', force_model: str = 'flv', exponent: float = 2.0, reserves: dict[str, float] = {}, fixed_activations: Table | None = None, skip_below: float = 0.1, limit_forces: bool = True, progress: typing.Any = None) -> dict:
    """
    Inverse dynamics, then static optimisation, along poses (frames × coordinates, rad/m) at `time`, as msk-so: objective 'torque' or 'opensim', force_model 'flv' or 'ideal', reserves {coordinate: optimal force}, fixed_activations a Table of actuator columns to hold (the grip override). Returns a dict: time, activation and force (frames × actuators), status (frames × status_labels), actuators, failed (frames not solved, each reported in its status row).
    """
def thesis_arm(mobl: Model, humerus: float, forearm: float, body_mass: float, hand: float = 0.08, sex: str = 'male') -> Model:
    """
    msk-model thesis-arm: the thesis' 5-DoF experiment arm from MoBL-ARMS, scaled to the segment lengths (m), de Leva masses for the body mass (kg), unused muscles removed (docs/scaling.md §4).
    """
def train_intent_model(trials: list[str], output: str, basis: int = 20, force_samples: int = 100, ridge: float = 1e-06, force_variance: float = 1.0, trajectory_variance: float = 1e-06, cv_folds: int = 3, cv_fraction: float = 0.3, space: str = 'cartesian') -> dict:
    """
    phri-mp train: pHRIP over trial manifests (each trial's robot log one demonstration), the variances by cv_folds-fold cross-validation unless cv_folds is 0; writes the model file (.json) atomically. space: cartesian (grip point and force in 3-D), planar, joints (pHRIP-q) or joints-planar.
    """
def trim_ends(num_samples: int, fs: float, seconds: float) -> tuple:
    """
    (first, count): the samples left after dropping `seconds` at both ends.
    """
def welch_psd(x: numpy.ndarray, fs: float, segment_length: int = 256, overlap: int = 128) -> tuple:
    """
    Welch's power spectral density: (frequency Hz, density).
    """
def windowed_gaussian_smooth(x: numpy.ndarray, window: int) -> numpy.ndarray:
    """
    MATLAB smoothdata(…, 'gaussian', window)'s.
    """
def write_sto(path: str, table: Table, significant_digits: int = 17) -> None:
    """
    Writes a Table as an OpenSim Storage file, atomically (all of it or nothing); 17 digits round-trip every double.
    """
def write_trc(path: str, markers: MarkerTable, significant_digits: int = 17) -> None:
    """
    Writes a .trc marker file atomically.
    """
__version__: str = '0.1.0'
