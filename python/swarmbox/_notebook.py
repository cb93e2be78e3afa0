"""Runs shown in notebooks: the verdicts of summary.json, the figures inline as data: URIs and the
video as a <video>, for a run's folder, a finished Simulation or the summary run() returns.
Plain text where there is no IPython."""
import base64
import html
import json
import os
import pathlib
import urllib.parse
import weakref
from typing import Any, Dict, List, Optional, Union

# the folder each Simulation last wrote (run(out=...), write_outputs(out)), for its _repr_html_
_folders: "weakref.WeakKeyDictionary[Any, pathlib.Path]" = weakref.WeakKeyDictionary()

VIDEO_EMBED_LIMIT = 20 << 20  # a larger video is linked, not copied into the notebook


class RunSummary(Dict[str, Any]):
    """summary.json as a dict (what Simulation.run returns), shown in a notebook as its verdicts
    and, when it was written to a folder, that folder's figures and video."""

    folder: Optional[pathlib.Path] = None

    def _repr_html_(self) -> str:
        return run_html(self, self.folder)


def _verdicts(summary: Dict[str, Any]) -> List[str]:
    """One line per judgement the run makes: its checks, collisions, warnings."""
    lines = []
    for check in (summary.get("expectations") or {}).get("checks", []):
        mark = "passed" if check.get("passed") else "FAILED"
        lines.append(f"{mark}: {check.get('check', '')}: {check.get('message', '')}")
    collisions = (summary.get("collisions") or {}).get("count")
    if collisions is not None:
        lines.append(f"collisions: {collisions}")
    lines += [f"warning: {w}" for w in summary.get("warnings", [])]
    return lines


def _data_uri(path: pathlib.Path, mime: str) -> str:
    return f"data:{mime};base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _link(path: pathlib.Path) -> str:
    # relative to the kernel's folder (the notebook's), as Jupyter serves files; percent-encoded, so
    # that a folder named "x' onerror='..." is a path, not markup
    try:
        relative = os.path.relpath(path)
    except ValueError:
        relative = str(path)
    return urllib.parse.quote(relative)


def run_html(summary: Optional[Dict[str, Any]], folder: Optional[pathlib.Path], embed: bool = True) -> str:
    """HTML for a run: title, verdicts, the figures (<img>) and the video (<video>) of its folder."""
    if summary is None and folder is not None and (folder / "summary.json").exists():
        summary = json.loads((folder / "summary.json").read_text())
    summary = summary or {}
    world = summary.get("world", {})
    title = html.escape(f"{world.get('name', 'swarmbox run')}: {summary.get('controller', '')}, "
                        f"{summary.get('steps', '?')} steps of {summary.get('dt', '?')} s")
    parts = [f"<div class='swarmbox-run'><h4>{title}</h4><ul>"]
    for line in _verdicts(summary):
        colour = "#a00" if line.startswith(("FAILED", "warning")) else "#060"
        parts.append(f"<li style='color:{colour}'>{html.escape(line)}</li>")
    parts.append("</ul>")
    if folder is not None:
        for png in sorted(folder.glob("*.png")):
            src = _data_uri(png, "image/png") if embed else _link(png)
            parts.append(f"<figure style='display:inline-block;margin:4px'><img src='{html.escape(src)}' width='360' "
                         f"alt='{html.escape(png.name)}'><figcaption>{html.escape(png.name)}</figcaption></figure>")
        for mp4 in sorted(folder.glob("*.mp4")):
            small = embed and mp4.stat().st_size <= VIDEO_EMBED_LIMIT
            src = _data_uri(mp4, "video/mp4") if small else _link(mp4)
            parts.append(f"<div><video controls width='480' src='{html.escape(src)}'></video></div>")
        if (folder / "report.html").exists():
            report = html.escape(_link(folder / "report.html"))
            parts.append(f"<p><a href='{report}' target='_blank'>report.html</a> in {html.escape(str(folder))}</p>")
    parts.append("</div>")
    return "".join(parts)


def simulation_html(sim: Any) -> str:
    """A Simulation's _repr_html_: where it is, and once done its run as run_html shows it."""
    head = html.escape(repr(sim))
    if not sim.done:
        return f"<p><code>{head}</code></p>"
    return f"<p><code>{head}</code></p>" + run_html(sim.summary(), _folders.get(sim))


def text(summary: Optional[Dict[str, Any]], folder: Optional[pathlib.Path]) -> str:
    """display()'s plain form: the verdicts and the files, one a line."""
    if summary is None and folder is not None and (folder / "summary.json").exists():
        summary = json.loads((folder / "summary.json").read_text())
    lines = _verdicts(summary or {})
    if folder is not None:
        lines += [str(p) for p in sorted(folder.iterdir()) if p.suffix in (".png", ".mp4", ".html")]
    return "\n".join(lines)


def display(run: Union[str, "os.PathLike[str]", Dict[str, Any], Any], embed: bool = True) -> None:
    """Shows a run inline in a notebook: a run's folder (what `swarmbox run --out` or
    run(out=...) wrote), the summary Simulation.run returned, or a finished Simulation. Figures
    are embedded as data: URIs (embed=False: linked); outside IPython it prints the verdicts and
    the files instead."""
    summary: Optional[Dict[str, Any]]
    folder: Optional[pathlib.Path]
    if isinstance(run, (str, os.PathLike)):
        summary, folder = None, pathlib.Path(run)
        if not (folder / "summary.json").exists():
            raise FileNotFoundError(f"{folder}: not a run's folder (no summary.json)")
    elif isinstance(run, dict):
        summary, folder = run, getattr(run, "folder", None)
    else:
        summary, folder = run.summary(), _folders.get(run)
    try:
        from IPython import get_ipython  # type: ignore[import]
        from IPython.display import HTML, display as show  # type: ignore[import]
    except ImportError:
        get_ipython = None
    if get_ipython is not None and get_ipython() is not None:
        show(HTML(run_html(summary, folder, embed)))
    else:
        print(text(summary, folder))


def remember_folders(cls: Any) -> None:
    """Makes cls.run return a RunSummary and cls.run/cls.write_outputs note the folder written."""
    import functools

    run, write = cls.run, cls.write_outputs

    def as_path(out: Any) -> str:
        # str, bytes or os.PathLike, read before the run (a wrong type is no error after it), and
        # absolute from the start: a law that calls os.chdir() moves nothing
        return os.path.abspath(os.fsdecode(os.fspath(out)))

    @functools.wraps(run)
    def run_and_note(self: Any, *given: Any, **kwargs: Any) -> RunSummary:
        args = list(given)
        if "out" in kwargs and kwargs["out"] is not None:
            kwargs["out"] = as_path(kwargs["out"])
        elif len(args) > 1 and args[1] is not None:
            args[1] = as_path(args[1])
        result = RunSummary(run(self, *args, **kwargs))
        out = kwargs.get("out", args[1] if len(args) > 1 else None)
        if out is not None:
            result.folder = _folders[self] = pathlib.Path(out)
        return result

    @functools.wraps(write)
    def write_and_note(self: Any, out: Any, **kwargs: Any) -> Any:
        out = as_path(out)
        written = write(self, out, **kwargs)
        _folders[self] = pathlib.Path(out)
        return written

    cls.run, cls.write_outputs = run_and_note, write_and_note
    cls._repr_html_ = simulation_html
