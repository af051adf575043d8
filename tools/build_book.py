#!/usr/bin/env python3
"""Execute the book's chapters for one blade file and build the HTML site.

    python tools/build_book.py --blade parameters/uh60a.yaml \
        [--study parameters/studies/default.yaml] [--out DIR] \
        [--chapter NAME] [--timeout S] [--jobs N] [--book-dir DIR]

Pipeline: every notebook chapter listed in ``<book-dir>/_toc.yml`` is read with
jupytext, checked against its ``parameters`` cell, executed with papermill
(kernel ``python3``, in a folder of its own whose files then move into the build
tree; ``--jobs`` chapters at a time) into a fresh temporary build folder, then
``jupyter-book build -n -W --keep-going`` turns that
folder into HTML (with Jupyter Book's own execution off).  Only when everything
succeeded is the new HTML swapped into the output folder; on any failure the
previous site is left exactly as it was.

Parameters: the study YAML maps chapter name (its ``file:`` entry in the toc)
to a mapping of parameters; an optional ``all:`` mapping is applied to every
chapter whose parameters cell declares the name.  The script itself always
passes ``blade`` (absolute path of the blade file) and, where declared,
``output_dir`` (``"."``: the chapter's own folder, where its figures and CSV
files land).  A parameter that a chapter does not declare is an error.

Exit codes: 0 success, 1 a chapter or the Sphinx build failed, 2 bad input
(blade file, study file, toc, parameters).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import hashlib
import multiprocessing
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DEFAULT_BOOK = REPO / "book"
DEFAULT_BLADE = REPO / "parameters" / "uh60a.yaml"
DEFAULT_STUDY = REPO / "parameters" / "studies" / "default.yaml"
BUILD = REPO / "build"
NUMBA_CACHE = BUILD / "numba_cache"
DEFAULT_TIMEOUT = 1800  # seconds per cell

# never copied from the book sources into the build folder
SKIP_NAMES = {"_build", "_executed", ".ipynb_checkpoints", "__pycache__", ".jupyter_cache"}
NOTEBOOK_SUFFIXES = (".md", ".ipynb")


class BuildError(Exception):
    """A failure reported to the user as one line, without a traceback."""

    def __init__(self, message: str, code: int = 1):
        super().__init__(message)
        self.code = code


def log(msg: str = "") -> None:
    print(msg, flush=True)


# --------------------------------------------------------------------------- toc


def _walk_toc(node, out: list[str]) -> None:
    if isinstance(node, dict):
        if "glob" in node:
            raise BuildError(f"_toc.yml: 'glob' entries are not supported ({node['glob']!r})", 2)
        if "file" in node:
            out.append(str(node["file"]))
        for key in ("parts", "chapters", "sections"):
            if key in node:
                _walk_toc(node[key], out)
    elif isinstance(node, list):
        for item in node:
            _walk_toc(item, out)


def read_toc(book_dir: Path) -> list[str]:
    """Document names (toc ``file:`` entries without suffix) in reading order."""
    import yaml

    toc_path = book_dir / "_toc.yml"
    if not toc_path.is_file():
        raise BuildError(f"no _toc.yml in {book_dir}", 2)
    toc = yaml.safe_load(toc_path.read_text()) or {}
    if "root" not in toc:
        raise BuildError(f"{toc_path}: no 'root' entry", 2)
    names = [str(toc["root"])]
    _walk_toc({k: v for k, v in toc.items() if k != "root"}, names)
    out = []
    for name in names:
        for suffix in NOTEBOOK_SUFFIXES + (".rst",):
            if name.endswith(suffix):
                name = name[: -len(suffix)]
        if name not in out:
            out.append(name)
    return out


def source_of(book_dir: Path, name: str) -> Path:
    for suffix in NOTEBOOK_SUFFIXES + (".rst",):
        path = book_dir / f"{name}{suffix}"
        if path.is_file():
            return path
    raise BuildError(f"_toc.yml lists '{name}' but {book_dir / name}.md does not exist", 2)


def _front_matter(text: str) -> dict:
    import yaml

    if not text.startswith("---"):
        return {}
    end = text.find("\n---", 3)
    if end < 0:
        return {}
    try:
        data = yaml.safe_load(text[3:end])
    except yaml.YAMLError:
        return {}
    return data if isinstance(data, dict) else {}


def is_notebook(path: Path) -> bool:
    """A chapter is executed if it is an .ipynb or a MyST notebook (.md with a kernelspec)."""
    if path.suffix == ".ipynb":
        return True
    if path.suffix != ".md":
        return False
    meta = _front_matter(path.read_text(encoding="utf-8"))
    return "kernelspec" in meta or "jupytext" in meta


# ------------------------------------------------------------------------ inputs


def load_study(path: Path, notebook_chapters: list[str]) -> tuple[dict, dict[str, dict]]:
    import yaml

    if not path.is_file():
        raise BuildError(f"study file not found: {path}", 2)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise BuildError(f"study file {path}: not valid YAML ({first})", 2) from None
    if not isinstance(data, dict):
        raise BuildError(f"study file {path}: expected a mapping of chapter name -> parameters", 2)
    common = data.pop("all", None) or {}
    if not isinstance(common, dict):
        raise BuildError(f"study file {path}: 'all' must be a mapping of parameters", 2)
    per_chapter: dict[str, dict] = {}
    for name, params in data.items():
        name = str(name)
        if name not in notebook_chapters:
            raise BuildError(
                f"study file {path}: '{name}' is not a notebook chapter of the book "
                f"(chapters: {', '.join(notebook_chapters)})",
                2,
            )
        params = params or {}
        if not isinstance(params, dict):
            raise BuildError(f"study file {path}: chapter '{name}' must map to a mapping of parameters", 2)
        per_chapter[name] = params
    for reserved in ("blade", "output_dir"):
        where = [n for n, p in per_chapter.items() if reserved in p] + (["all"] if reserved in common else [])
        if where:
            raise BuildError(
                f"study file {path}: '{reserved}' is set by the build script, not the study (in {', '.join(where)})",
                2,
            )
    return common, per_chapter


def validate_blade(blade: Path) -> None:
    """Check the blade file with the kernel's own loader, if the kernel exists yet."""
    if not blade.is_file():
        raise BuildError(f"blade file not found: {blade}", 2)
    if str(REPO / "kernel") not in sys.path:
        sys.path.insert(0, str(REPO / "kernel"))
    try:
        import rotorflutter  # noqa: F401
    except ModuleNotFoundError as exc:
        if exc.name != "rotorflutter":
            raise BuildError(f"cannot import rotorflutter: {_one_line(exc)}", 1) from None
        log("note: rotorflutter is not importable; blade file not validated")
        return
    except Exception as exc:  # noqa: BLE001 - a broken kernel: say so in one line
        raise BuildError(f"cannot import rotorflutter: {type(exc).__name__}: {_one_line(exc)}", 1) from None
    load_blade = getattr(rotorflutter, "load_blade", None)
    blade_error = getattr(rotorflutter, "BladeFileError", None)
    if load_blade is None or blade_error is None:
        log("note: rotorflutter has no load_blade/BladeFileError yet; blade file not validated")
        return
    try:
        load_blade(blade)
    except blade_error as exc:
        raise BuildError(str(exc).strip().splitlines()[0] if str(exc).strip() else f"bad blade file {blade}", 2) from None


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# ------------------------------------------------------------------ the chapters


class Chapter:
    def __init__(self, name: str, source: Path, build_root: Path, staging: Path):
        self.name = name
        self.source = source
        self.ipynb = build_root / f"{name}.ipynb"  # executed notebook, read by Sphinx
        self.staged = staging / f"{name}.ipynb"  # unexecuted input for papermill
        # kernel sockets, one prefix per chapter (kernels run side by side); short: unix sockets max ~107 chars
        self.ipc = staging / ("k" + hashlib.sha1(name.encode()).hexdigest()[:8])
        self.cwd = staging / "run" / name  # the kernel's folder: output_dir "." writes here, nothing else does
        self.build_root = build_root
        self.declared: dict = {}
        self.params_cell = -1
        self.params: dict = {}

    def convert(self) -> None:
        import jupytext
        import nbformat

        try:
            nb = jupytext.read(self.source)
        except Exception as exc:  # noqa: BLE001 - report any reader failure as one line
            raise BuildError(f"chapter '{self.name}': cannot read {self.source.name} ({_one_line(exc)})", 2) from None
        tagged = [i for i, cell in enumerate(nb.cells) if "parameters" in cell.get("metadata", {}).get("tags", [])]
        if len(tagged) != 1:
            raise BuildError(
                f"chapter '{self.name}': expected exactly one cell tagged 'parameters', found {len(tagged)}", 2
            )
        self.params_cell = tagged[0]
        self.staged.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, self.staged)

    def inspect(self) -> None:
        import papermill

        try:
            self.declared = papermill.inspect_notebook(str(self.staged))
        except Exception as exc:  # noqa: BLE001
            raise BuildError(f"chapter '{self.name}': cannot parse its parameters cell ({_one_line(exc)})", 2) from None

    def set_params(self, common: dict, own: dict, blade: Path) -> None:
        for key in own:
            if key not in self.declared:
                raise BuildError(
                    f"chapter '{self.name}': parameter '{key}' is not declared in its parameters cell "
                    f"(declared: {', '.join(self.declared) or 'none'})",
                    2,
                )
        if "blade" not in self.declared:
            raise BuildError(f"chapter '{self.name}': parameter 'blade' is not declared in its parameters cell", 2)
        params = {k: v for k, v in common.items() if k in self.declared}
        params.update(own)
        for key, value in params.items():
            problem = type_mismatch(value, self.declared[key].get("default"))
            if problem:
                raise BuildError(f"chapter '{self.name}': parameter '{key}' {problem}", 2)
        params["blade"] = str(blade)
        if "output_dir" in self.declared:
            params["output_dir"] = "."
        self.params = params

    def source_cell(self, executed_index: int) -> int:
        """Map an index in the executed notebook back to the chapter's own cells."""
        injected = self.params_cell + 1
        return executed_index - 1 if executed_index > injected else executed_index

    def _kernel_config(self):
        """Talk to the kernel over local IPC sockets (in the temporary folder), not TCP."""
        from traitlets.config import Config

        cfg = Config()
        cfg.KernelManager.transport = "ipc"
        cfg.KernelManager.ip = str(self.ipc)
        return cfg

    def execute(self, timeout: float) -> None:
        import papermill
        from papermill.exceptions import PapermillExecutionError

        self.ipynb.parent.mkdir(parents=True, exist_ok=True)
        if self.cwd.exists():
            shutil.rmtree(self.cwd)
        self.cwd.mkdir(parents=True)
        try:
            papermill.execute_notebook(
                str(self.staged),
                str(self.ipynb),
                parameters=self.params,
                kernel_name="python3",
                cwd=str(self.cwd),
                execution_timeout=timeout,
                progress_bar=False,
                log_output=False,
                request_save_on_cell_execute=True,
                config=self._kernel_config(),
                # jupyter_client interrupts every kernel before shutting it down; a kernel caught handling a
                # message then logs "KeyboardInterrupt caught in kernel" as an ERROR though nothing failed
                extra_arguments=["--IPKernelApp.log_level=CRITICAL"],
            )
        except PapermillExecutionError as exc:
            evalue = " ".join(str(exc.evalue or "").split())
            if len(evalue) > 300:
                evalue = evalue[:297] + "..."
            if exc.cell_index == self.params_cell + 1:
                where = "the injected parameters cell"
            else:
                where = f"cell {self.source_cell(exc.cell_index)}"
            first = next((ln.strip() for ln in str(exc.source or "").splitlines() if ln.strip()), "")
            if len(first) > 60:
                first = first[:57] + "..."
            raise BuildError(
                f"chapter '{self.name}' failed in {where} ({first!r}): {exc.ename}: {evalue}".rstrip(": "), 1
            ) from None
        except Exception as exc:  # noqa: BLE001 - timeouts, dead kernels, missing kernelspec
            raise BuildError(f"chapter '{self.name}' failed: {type(exc).__name__}: {_one_line(exc)}", 1) from None
        self._present_parameters()

    def written(self) -> list[str]:
        """The files the chapter wrote (paths relative to its folder)."""
        return sorted(f.relative_to(self.cwd).as_posix() for f in self.cwd.rglob("*") if f.is_file())

    def move_outputs(self, owners: dict[str, str]) -> list[str]:
        """Move the chapter's files into the build tree; a name another chapter (or the book) has is an error."""
        files = self.written()
        for rel in files:
            if rel in owners or (self.build_root / rel).exists():
                other = owners.get(rel, "the book's sources")
                raise BuildError(f"chapter '{self.name}' wrote {rel}, which {other} also has: "
                                 "give the file another name", 1)
        for rel in files:
            dest = self.build_root / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(str(self.cwd / rel), str(dest))
            owners[rel] = f"chapter '{self.name}'"
        return files

    def _present_parameters(self) -> None:
        """Show the reader one parameters cell: the values this build used.

        The chapter's defaults cell is tagged ``remove-cell`` and the injected cell is
        headed as this build's parameters, with paths inside the checkout written
        relative to it (the values are the same files).
        """
        import nbformat

        nb = nbformat.read(str(self.ipynb), as_version=4)
        injected = [c for c in nb.cells if "injected-parameters" in c.get("metadata", {}).get("tags", [])]
        if not injected:
            return
        for cell in nb.cells:
            tags = cell.get("metadata", {}).get("tags", [])
            if "parameters" in tags and "remove-cell" not in tags:
                tags.append("remove-cell")
        src = injected[0].source.replace(str(REPO) + "/", "")
        src = src.replace("# Parameters", "# Parameters of this build", 1)
        injected[0].source = src
        nbformat.write(nb, str(self.ipynb))


def _kind(value) -> str | None:
    """The kind of a parameter value a study may give: 'a number', 'a list of numbers', … (None: any)."""
    if value is None:
        return None
    if isinstance(value, bool):
        return "true or false"
    if isinstance(value, (int, float)):
        return "a whole number" if isinstance(value, int) else "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, (list, tuple)):
        kinds = {_kind(v) for v in value}
        if kinds <= {"a whole number", "a number"} and kinds:
            return "a list of numbers"
        if kinds == {"a string"}:
            return "a list of strings"
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return None


def type_mismatch(value, default_source: str | None) -> str | None:
    """Why a study's ``value`` does not fit a parameter whose default in the chapter is ``default_source``
    (None when it fits, or when the default is not a literal or is None)."""
    import ast

    try:
        default = ast.literal_eval(default_source) if default_source else None
    except (ValueError, SyntaxError):
        return None
    want, got = _kind(default), _kind(value)
    if want is None or got == want:
        return None
    if want == "a number" and got == "a whole number":
        return None  # 5 where 5.0 is declared
    if want.startswith("a list") and isinstance(value, (list, tuple)) and (not value or want == "a list"):
        return None  # an empty list, or any list where the default mixes kinds
    return f"must be {want} (the chapter's default is {default_source}), got {value!r}"


def _execute(ch: Chapter, timeout: float) -> tuple[float, str | None, int]:
    """Run one chapter (in a worker process): seconds, and the one-line error and exit code if it failed."""
    t0 = time.monotonic()
    try:
        ch.execute(timeout)
    except BuildError as exc:
        return time.monotonic() - t0, str(exc), exc.code
    return time.monotonic() - t0, None, 0


def default_jobs() -> int:
    """Chapters executed at a time by default: one per core (each kernel is single-threaded)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def execute_chapters(pending: list, jobs: int, timeout: float, total: int):
    """Execute ``pending`` [(index, Chapter)] ``jobs`` at a time; yield (index, Chapter, seconds, error, code)
    as each finishes. After a failure no further chapter starts; the running ones finish."""
    if jobs <= 1 or len(pending) <= 1:
        for i, ch in pending:
            log(f"[{i}/{total}] {ch.name}: executing ...")
            yield (i, ch, *_execute(ch, timeout))
        return
    ctx = multiprocessing.get_context("fork")
    queue = list(pending)
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
        running = {}
        failed = False

        def start():
            i, ch = queue.pop(0)
            log(f"[{i}/{total}] {ch.name}: executing ...")
            running[pool.submit(_execute, ch, timeout)] = (i, ch)

        while queue and len(running) < jobs:
            start()
        while running:
            done, _ = concurrent.futures.wait(running, return_when=concurrent.futures.FIRST_COMPLETED)
            for fut in done:
                i, ch = running.pop(fut)
                try:
                    result = fut.result()
                except Exception as exc:  # noqa: BLE001 - a worker that died
                    result = (0.0, f"chapter '{ch.name}' failed: {type(exc).__name__}: {_one_line(exc)}", 1)
                failed = failed or result[1] is not None
                yield (i, ch, *result)
            while queue and not failed and len(running) < jobs:
                start()


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text[:300] if text else type(exc).__name__


# ---------------------------------------------------------------------- building


def copy_sources(book_dir: Path, dest: Path, notebook_sources: set[Path]) -> None:
    """Copy everything Sphinx needs except the notebook chapters themselves."""

    def ignore(folder: str, names: list[str]) -> set[str]:
        skipped = {n for n in names if n in SKIP_NAMES}
        for n in names:
            if (Path(folder) / n).resolve() in notebook_sources:
                skipped.add(n)
        return skipped

    shutil.copytree(book_dir, dest, ignore=ignore, symlinks=False)


#: Where each chapter's own source is copied in the build tree, for its download link (not a page).
SOURCES_FOR_DOWNLOAD = "_chapter_sources"


def add_downloads(ch: Chapter, files: list[str]) -> None:
    """End the chapter's page with download links: the files it wrote, its source and the executed notebook.

    Only the build tree's copy changes (the kept executed notebook stays as papermill wrote it).
    """
    import nbformat

    dest = ch.build_root / SOURCES_FOR_DOWNLOAD / ch.source.name
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(ch.source, dest)
    links = [f"{{download}}`{Path(f).name} <{f}>`" for f in files]
    text = ("Downloads of this chapter: "
            + (f"the files it wrote, {', '.join(links)}; " if links else "")
            + f"its source, {{download}}`{ch.source.name} <{SOURCES_FOR_DOWNLOAD}/{ch.source.name}>`; "
            + f"the executed notebook, {{download}}`{ch.name}.ipynb <{ch.name}.ipynb>` (it re-runs from any "
            + "folder where the `rotorflutter` kernel is installed).")
    nb = nbformat.read(str(ch.ipynb), as_version=4)
    cell = nbformat.v4.new_markdown_cell(text)
    cell.metadata["tags"] = ["downloads"]
    nb.cells.append(cell)
    nbformat.write(nb, str(ch.ipynb))


def run_sphinx(src: Path, log_path: Path) -> Path:
    jb = Path(sys.executable).parent / "jupyter-book"
    cmd = [str(jb) if jb.exists() else "jupyter-book", "build", str(src), "-n", "-W", "--keep-going"]
    with open(log_path, "w") as fh:
        proc = subprocess.run(cmd, stdout=fh, stderr=subprocess.STDOUT, text=True)
    html = src / "_build" / "html"
    if proc.returncode != 0 or not (html / "index.html").is_file():
        lines = log_path.read_text(errors="replace").splitlines()
        problems = [ln for ln in lines if "WARNING" in ln or "ERROR" in ln or "Error" in ln]
        for ln in problems[:30]:
            log(f"  {ln}")
        raise BuildError(
            f"jupyter-book build failed ({len(problems)} warning/error lines; full log: {log_path})", 1
        )
    return html


def replace_dir(new: Path, target: Path, ignore=None) -> None:
    """Swap ``new`` in at ``target``: copy it beside, rename the old away, rename the copy in,
    delete the old. ``target`` is whole at every moment a reader can see it."""
    target.parent.mkdir(parents=True, exist_ok=True)
    stamp = f"{os.getpid()}-{int(time.time() * 1000)}"
    staged = target.parent / f".{target.name}.new-{stamp}"
    old = target.parent / f".{target.name}.old-{stamp}"
    shutil.copytree(new, staged, ignore=ignore)
    if target.exists():
        target.rename(old)
    staged.rename(target)
    shutil.rmtree(old, ignore_errors=True)


def publish(new_html: Path, out: Path) -> None:
    """Swap the new site in (see :func:`replace_dir`)."""
    replace_dir(new_html, out)


def default_tag(blade: Path, study: Path) -> str:
    """Name of a build: the blade file's stem.  Only the default blade run with
    another study gets the study's stem appended, so that nothing but the
    default blade with the default study ever lands in book/_build/html."""
    if blade == DEFAULT_BLADE and study != DEFAULT_STUDY:
        return f"{blade.stem}-{study.stem}"
    return blade.stem


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--blade", type=Path, default=DEFAULT_BLADE, help="blade YAML file (default: %(default)s)")
    ap.add_argument("--study", type=Path, default=DEFAULT_STUDY, help="study YAML: chapter -> parameters")
    ap.add_argument(
        "--out",
        type=Path,
        help="HTML output folder (default: book/_build/html for the default blade and study, "
        "else build/books/<blade-stem>/html)",
    )
    ap.add_argument("--chapter", metavar="NAME", help="re-execute only this chapter, re-using the others' kept notebooks")
    ap.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT, help="per-cell execution timeout in seconds")
    ap.add_argument("--jobs", type=int, default=default_jobs(),
                    help="chapters executed at a time (default: one per core, %(default)s here)")
    ap.add_argument("--book-dir", type=Path, default=DEFAULT_BOOK, help="book sources (default: %(default)s)")
    ap.add_argument("--executed-dir", type=Path, help="where executed notebooks are kept (default: build/executed/<tag>)")
    ap.add_argument("--no-html", action="store_true", help="execute the chapters only (into the executed folder)")
    return ap.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        return build(args)
    except BuildError as exc:
        print(f"error: {exc}", file=sys.stderr, flush=True)
        return exc.code
    except KeyboardInterrupt:
        print("error: interrupted; the published site was not changed", file=sys.stderr)
        return 130


def build(args: argparse.Namespace) -> int:
    t_start = time.monotonic()
    if args.jobs < 1:
        raise BuildError(f"--jobs must be at least 1, got {args.jobs}", 2)
    book_dir = args.book_dir.resolve()
    blade = args.blade.resolve()
    study = args.study.resolve()
    tag = default_tag(blade, study)
    is_default = book_dir == DEFAULT_BOOK and blade == DEFAULT_BLADE and study == DEFAULT_STUDY
    if args.out is not None:
        out = args.out.resolve()
    elif is_default:
        out = DEFAULT_BOOK / "_build" / "html"
    elif book_dir == DEFAULT_BOOK:
        out = BUILD / "books" / tag / "html"
    else:
        out = book_dir / "_build" / "books" / tag / "html"
    if args.executed_dir is not None:
        kept = args.executed_dir.resolve()
    elif book_dir == DEFAULT_BOOK:
        kept = BUILD / "executed" / tag
    else:
        kept = book_dir / "_build" / "executed" / tag

    # Environment for the kernels papermill starts (they inherit os.environ).
    NUMBA_CACHE.mkdir(parents=True, exist_ok=True)
    os.environ["NUMBA_CACHE_DIR"] = str(NUMBA_CACHE)
    os.environ.pop("MPLBACKEND", None)  # keep the inline backend: figures must be captured
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    os.environ.setdefault("JUPYTER_PLATFORM_DIRS", "1")
    kernel_path = str(REPO / "kernel")
    pp = os.environ.get("PYTHONPATH", "")
    if kernel_path not in pp.split(os.pathsep):
        os.environ["PYTHONPATH"] = kernel_path + (os.pathsep + pp if pp else "")

    if not book_dir.is_dir():
        raise BuildError(f"book folder not found: {book_dir}", 2)
    validate_blade(blade)

    names = read_toc(book_dir)
    sources = {name: source_of(book_dir, name) for name in names}
    nb_names = [n for n in names if is_notebook(sources[n])]
    common, per_chapter = load_study(study, nb_names)
    if args.chapter is not None:
        chapter_arg = args.chapter.removesuffix(".md").removesuffix(".ipynb")
        if chapter_arg not in nb_names:
            raise BuildError(f"--chapter: '{args.chapter}' is not a notebook chapter (chapters: {', '.join(nb_names)})", 2)
    else:
        chapter_arg = None

    tmp_root = Path(tempfile.mkdtemp(prefix="rotorflutter-book-"))
    try:
        src = tmp_root / "book"
        staging = tmp_root / "staging"
        copy_sources(book_dir, src, {sources[n].resolve() for n in nb_names})
        chapters = [Chapter(n, sources[n], src, staging) for n in nb_names]

        # Check every chapter's parameters before anything runs.
        for ch in chapters:
            ch.convert()
            ch.inspect()
            ch.set_params(common, per_chapter.get(ch.name, {}), blade)

        manifest_path = kept / "manifest.json"
        manifest: dict = {}  # the last build's: chapters to re-use (--chapter) and their times (the order)
        if manifest_path.is_file():
            try:
                manifest = json.loads(manifest_path.read_text())
            except ValueError:
                manifest = {}
        blade_hash = sha256(blade)
        new_manifest: dict = {"chapters": {}}

        log(f"book {book_dir} | blade {blade} | study {study} | {args.jobs} chapter(s) at a time")
        pending = []
        for i, ch in enumerate(chapters, 1):
            record = {
                "source_sha256": sha256(ch.source),
                "blade_sha256": blade_hash,
                "params": json.loads(json.dumps(ch.params, default=str)),
            }
            old = manifest.get("chapters", {}).get(ch.name)
            reusable = (
                chapter_arg is not None
                and ch.name != chapter_arg
                and old is not None
                and all(old.get(k) == v for k, v in record.items())
                and (kept / f"{ch.name}.ipynb").is_file()
                and all((kept / f).is_file() for f in old.get("files", []))
            )
            if reusable:
                for rel in [f"{ch.name}.ipynb", *old.get("files", [])]:
                    (src / rel).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy2(kept / rel, src / rel)
                record["files"] = old.get("files", [])
                record["seconds"] = old.get("seconds")
                new_manifest["chapters"][ch.name] = record
                log(f"[{i}/{len(chapters)}] {ch.name}: re-using {kept / (ch.name + '.ipynb')}")
                continue
            pending.append((i, ch, record, old))

        # Longest first (by the last build's times, where known), so the slowest chapter does not start last.
        order = sorted(pending, key=lambda t: -float((t[3] or {}).get("seconds") or 0.0))
        records = {ch.name: record for _, ch, record, _ in pending}
        owners = {rel: f"chapter '{name}'" for name, rec in new_manifest["chapters"].items()
                  for rel in rec.get("files", [])}
        failures = []
        for i, ch, seconds, error, code in execute_chapters([(i, ch) for i, ch, _, _ in order], args.jobs,
                                                             args.timeout, len(chapters)):
            if error is not None:
                failures.append((i, ch, error, code))
                log(f"[{i}/{len(chapters)}] {ch.name}: failed after {seconds:.1f} s")
                continue
            record = records[ch.name]
            record["files"] = ch.move_outputs(owners)
            record["seconds"] = round(seconds, 1)
            new_manifest["chapters"][ch.name] = record
            log(f"[{i}/{len(chapters)}] {ch.name}: done in {seconds:.1f} s")
        if failures:
            i, ch, error, code = min(failures, key=lambda t: t[0])  # the first in the book's order
            if ch.ipynb.is_file():
                failed = kept.parent / f"{kept.name}.failed" / f"{ch.name}.ipynb"
                failed.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(ch.ipynb, failed)
                log(f"note: the partly executed notebook is kept at {failed}")
            raise BuildError(error, code)
        new_manifest["chapters"] = {ch.name: new_manifest["chapters"][ch.name] for ch in chapters}

        # Keep the executed tree (notebooks + the files the chapters wrote).
        kept_tmp = tmp_root / "kept"
        shutil.copytree(src, kept_tmp, ignore=shutil.ignore_patterns("_build"))
        (kept_tmp / "manifest.json").write_text(json.dumps(new_manifest, indent=1) + "\n")
        replace_dir(kept_tmp, kept, ignore=shutil.ignore_patterns("_build"))

        if args.no_html:
            log(f"executed notebooks in {kept} ({time.monotonic() - t_start:.0f} s)")
            return 0

        for ch in chapters:
            add_downloads(ch, new_manifest["chapters"][ch.name].get("files", []))
        log("building HTML with jupyter-book ...")
        (BUILD / "logs").mkdir(parents=True, exist_ok=True)
        sphinx_log = BUILD / "logs" / f"sphinx-{tag}.log"
        html = run_sphinx(src, sphinx_log)
        publish(html, out)
    finally:
        shutil.rmtree(tmp_root, ignore_errors=True)

    log(f"built in {time.monotonic() - t_start:.0f} s")
    log(f"open file://{out / 'index.html'}")
    log(f"or serve it: python -m http.server -d {out} 8000  (then http://127.0.0.1:8000/)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
