"""Committed results read from git: every version of a file (`git log --follow`, `git show`), and
the commit date of the revision a results file names."""
import functools
import os
import subprocess


def git(cwd, *args):
    """git's output, or None where it fails (not a repository, no such revision or folder)."""
    try:
        r = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True)
    except OSError:
        return None
    return r.stdout if r.returncode == 0 else None


@functools.lru_cache(maxsize=None)
def commit_date(cwd, commit):
    """The committer date of `commit` (any prefix git resolves), or None."""
    out = git(cwd, "show", "-s", "--format=%cI", commit + "^{commit}", "--")
    return out.strip() or None if out else None


def versions(path):
    """(the repository's top folder, [(commit, path in that commit, text)] of every committed
    version of `path`, oldest first, renames followed). Raises ValueError when the path is not
    in a git repository's history."""
    where = os.path.dirname(os.path.abspath(path)) or "."
    top = git(where, "rev-parse", "--show-toplevel")
    if not top:
        raise ValueError(f"{path} is not inside a git repository")
    top = top.strip()
    rel = os.path.relpath(os.path.abspath(path), top)
    log = git(top, "log", "--follow", "--format=%H", "--name-only", "--", rel)
    if not log:
        raise ValueError(f"{path} has no committed version")
    out, commit = [], None
    for line in log.splitlines():
        if not line.strip():
            continue
        if len(line) == 40 and all(ch in "0123456789abcdef" for ch in line):
            commit = line
            continue
        text = git(top, "show", f"{commit}:{line}")
        if text is not None:  # None: deleted in that commit
            out.append((commit, line, text))
    out.reverse()
    return top, out
