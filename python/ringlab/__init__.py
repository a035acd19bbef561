"""ringlab from Python: the top compression ring's tribodynamics.

The same solver as the ``ringlab`` command line and explorer, built into
this package. Presets are the TOML files of the repository's ``presets/``
(a path), or a dict from :func:`load_preset`; overrides are the preset's
dotted keys, as ``--set`` takes them::

    import ringlab
    r = ringlab.run("presets/crf450r_motored.toml", set={"engine.speed_rpm": 3000})
    r.summary["mean_power_friction_W"]      # the keys of summary.json
    r.cycle["h_min_um"]                     # the columns of cycle.csv (numpy)
    r.to_pandas()                           # cycle.csv as a DataFrame

Errors raise :class:`RinglabError` with the message the command line
prints. Runs release the GIL and stop with ``KeyboardInterrupt`` on Ctrl-C.
"""

from __future__ import annotations

import itertools
import json
import os
import tempfile
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _ringlab
from ._ringlab import RinglabError

__all__ = [
    "RinglabError",
    "Result",
    "Modes",
    "Conform",
    "run",
    "sweep",
    "modes",
    "conform",
    "load_preset",
]

Preset = Union[str, os.PathLike, Mapping[str, Any]]


def _value_text(v: Any) -> str:
    """A Python value as the TOML text ``--set`` takes."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, np.integer, np.floating)):
        return repr(float(v)) if isinstance(v, (float, np.floating)) else str(int(v))
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ",".join(_value_text(x) for x in v) + "]"
    raise RinglabError(f"cannot pass {v!r} as a preset value (numbers, strings, booleans and lists)")


def _sets(set: Optional[Union[Mapping[str, Any], Sequence[str]]], model: Optional[str] = None) -> List[str]:
    out: List[str] = []
    if set is None:
        pass
    elif isinstance(set, Mapping):
        out = [f"{k}={_value_text(v)}" for k, v in set.items()]
    else:
        out = [str(s) for s in set]
    if model is not None:
        out.append(f"model.kind={model}")
    return out


def _preset_args(preset: Preset):
    """(text or path, is_text, base_dir) for the compiled core."""
    if isinstance(preset, Mapping):
        base = preset.get("__base_dir__", ".")
        body = {k: v for k, v in preset.items() if k != "__base_dir__"}
        return _ringlab.toml_from_json(json.dumps(body)), True, str(base)
    return os.fspath(preset), False, None


class Result:
    """One run: ``summary`` (dict, the keys of summary.json), ``cycle``
    (dict of numpy arrays, the columns of cycle.csv, full precision)."""

    def __init__(self, summary_json: str, names: List[str], columns: List[List[float]], fields_csv: Optional[str]):
        self.summary: Dict[str, Any] = json.loads(summary_json)
        self.cycle: Dict[str, np.ndarray] = {n: np.asarray(c, dtype=float) for n, c in zip(names, columns)}
        self._fields_csv = fields_csv

    def to_pandas(self):
        """cycle.csv as a pandas DataFrame (pandas must be installed)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Result.to_pandas needs pandas: pip install pandas") from e
        return pd.DataFrame(self.cycle)

    def fields(self, angle: Optional[float] = None) -> Dict[str, np.ndarray]:
        """The film fields (the columns of fields.csv: crank_deg, theta_deg,
        x_mm, h_um, p_MPa, cavitated) kept by ``run(..., fields=...)``, at
        the kept crank angle nearest ``angle`` (°), or all of them."""
        if self._fields_csv is None:
            raise RinglabError("no fields were kept: run with fields=[angles] or fields='all'")
        lines = self._fields_csv.strip().splitlines()
        header = lines[0].split(",")
        data = np.array([[float(x) for x in l.split(",")] for l in lines[1:]], dtype=float).reshape(-1, len(header))
        cols = {h: data[:, i] for i, h in enumerate(header)}
        if angle is None:
            return cols
        kept = np.unique(cols["crank_deg"])
        if kept.size == 0:
            return cols
        at = kept[np.argmin(np.abs(kept - angle))]
        mask = cols["crank_deg"] == at
        return {h: v[mask] for h, v in cols.items()}

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<ringlab.Result {s.get('model')}: P_f = {s.get('mean_power_friction_W'):.4g} W, "
            f"min h = {s.get('min_h_um'):.4g} µm, {s.get('cycles')} cycles>"
        )


def run(
    preset: Preset,
    model: Optional[str] = None,
    set: Optional[Union[Mapping[str, Any], Sequence[str]]] = None,
    fields: Optional[Union[str, Iterable[float]]] = None,
) -> Result:
    """Runs one case to its periodic cycle, as ``ringlab run`` does.

    preset: a preset file, or a dict from :func:`load_preset`.
    model: "rigid", "flexible" or "blowby" (default: the preset's).
    set: overrides, {"engine.speed_rpm": 4000} or ["engine.speed_rpm=4000"].
    fields: "all" or crank angles (°) whose film fields to keep.
    """
    text, is_text, base = _preset_args(preset)
    f = None
    if fields is not None:
        f = [float("nan")] if fields == "all" else [float(a) for a in fields]
    out = _ringlab.run(text, _sets(set, model), is_text=is_text, base_dir=base, fields=f)
    return Result(*out)


def load_preset(preset: Preset, set: Optional[Union[Mapping[str, Any], Sequence[str]]] = None) -> Dict[str, Any]:
    """The preset as a dict of its sections (validated as the command line
    does); edit it and pass it back to :func:`run`."""
    text, is_text, base = _preset_args(preset)
    d = json.loads(_ringlab.preset_json(text, _sets(set), is_text=is_text, base_dir=base))
    if not is_text:
        d["__base_dir__"] = os.path.dirname(os.path.abspath(os.fspath(preset)))
    elif isinstance(preset, Mapping) and "__base_dir__" in preset:
        d["__base_dir__"] = preset["__base_dir__"]
    return d


class Modes:
    """The installed ring's in-plane modes: ``frequency_hz``, ``kind``,
    ``theta_deg`` (stations), ``radial`` and ``tangential`` shapes
    (modes × stations)."""

    def __init__(self, f, kinds, theta, u, w):
        self.frequency_hz = np.asarray(f, dtype=float)
        self.kind = list(kinds)
        self.theta_deg = np.asarray(theta, dtype=float)
        self.radial = np.asarray(u, dtype=float)
        self.tangential = np.asarray(w, dtype=float)

    def __repr__(self) -> str:
        return f"<ringlab.Modes {len(self.kind)} modes, {self.frequency_hz[-1]:.1f} Hz highest>"


def modes(preset: Preset, count: int = 8, set: Optional[Union[Mapping[str, Any], Sequence[str]]] = None) -> Modes:
    """The installed ring's natural frequencies and mode shapes (``ringlab modes``)."""
    text, is_text, base = _preset_args(preset)
    return Modes(*_ringlab.modes(text, _sets(set), count=count, is_text=is_text, base_dir=base))


class Conform:
    """The installed ring's static fit to the bore (``ringlab conform``):
    ``summary`` (conform.json) and ``table`` (conform.csv, numpy columns)."""

    def __init__(self, summary: Dict[str, Any], table: Dict[str, np.ndarray]):
        self.summary = summary
        self.table = table


def conform(
    preset: Union[str, os.PathLike],
    set: Optional[Union[Mapping[str, Any], Sequence[str]]] = None,
    z_mm: Optional[float] = None,
    back_pressure_bar: Optional[float] = None,
    out: Optional[Union[str, os.PathLike]] = None,
) -> Conform:
    """``ringlab conform``: contact load and gap round the ring. With
    ``out``, its files (CSV, JSON, SVG, PNG) are kept there."""
    with tempfile.TemporaryDirectory() as tmp:
        d = os.fspath(out) if out is not None else tmp
        _ringlab.conform(os.fspath(preset), _sets(set), d, z_mm=z_mm, back_pressure_bar=back_pressure_bar)
        with open(os.path.join(d, "conform.json")) as f:
            summary = json.load(f)
        with open(os.path.join(d, "conform.csv")) as f:
            lines = f.read().strip().splitlines()
    header = lines[0].split(",")
    data = np.array([[float(x) for x in l.split(",")] for l in lines[1:]], dtype=float)
    return Conform(summary, {h: data[:, i] for i, h in enumerate(header)})


def _cases(vary: Mapping[str, Sequence[Any]]):
    """The cartesian product of ``vary``, first key slowest (the order of
    ``ringlab sweep``): a list of [(key, value text)]."""
    axes = [(k, [_value_text(v) for v in vals]) for k, vals in vary.items()]
    for k, vals in axes:
        if not vals:
            raise RinglabError(f"--vary {k}=: no values given")
    return [list(zip([k for k, _ in axes], combo)) for combo in itertools.product(*[v for _, v in axes])]


def _run_case(preset, fixed, case):
    """One sweep case's summary (a dask task: runs in the worker)."""
    text, is_text, base = preset
    sets = list(fixed) + [f"{k}={v}" for k, v in case]
    return json.loads(_ringlab.run_many(text, [sets], is_text=is_text, base_dir=base)[0])


def sweep(
    preset: Preset,
    vary: Mapping[str, Sequence[Any]],
    set: Optional[Union[Mapping[str, Any], Sequence[str]]] = None,
    client=None,
):
    """The cartesian product of ``vary`` ({key: values}), as ``ringlab
    sweep``: a pandas DataFrame with one row per case, the columns of
    sweep.csv (the varied keys, then the summary columns).

    Without ``client`` the cases run in parallel in this process (all
    cores). With a ``dask.distributed`` client they are mapped over its
    workers, one task per case.
    """
    import pandas as pd

    cases = _cases(vary)
    p = _preset_args(preset)
    fixed = _sets(set)
    case_sets = [fixed + [f"{k}={v}" for k, v in c] for c in cases]
    if client is None:
        # run_many checks every case before it runs any.
        summaries = [json.loads(s) for s in _ringlab.run_many(p[0], case_sets, is_text=p[1], base_dir=p[2])]
    else:
        # Every case is checked here before any is sent (as the command
        # line does): a bad value fails at once, not on a worker.
        for sets in case_sets:
            _ringlab.preset_json(p[0], sets, is_text=p[1], base_dir=p[2])
        futures = client.map(_run_case, [p] * len(cases), [fixed] * len(cases), cases, pure=False)
        summaries = client.gather(futures)
    columns = _ringlab.sweep_columns()
    rows = []
    originals = list(itertools.product(*vary.values()))
    for case, original, s in zip(cases, originals, summaries):
        row: Dict[str, Any] = {}
        # The varied values as given (a number, a string, a list).
        for (k, _), v in zip(case, original):
            row[k] = float(v) if isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) else v
        for c in columns:
            v = s.get(c)
            # summary.json writes a quantity the model does not compute
            # (the gas power of the rigid ring) as null; sweep.csv as nan.
            row[c] = float("nan") if v is None else v
        rows.append(row)
    return pd.DataFrame(rows, columns=list(vary.keys()) + list(columns))
