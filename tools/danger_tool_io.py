"""Input handling shared by the danger developer tools (tools/danger_margins.py, tools/danger_replay.py):
bad input is one line naming the file or option and what is allowed, with exit code 2; the monitor's
thresholds file (data/danger/thresholds.toml) is read as TOML. Python 3.11 or newer (tomllib)."""
import sys

if sys.version_info < (3, 11):  # tomllib, the thresholds file's reader, came with 3.11
    prog = sys.argv[0].rsplit("/", 1)[-1] or "python3"
    sys.stderr.write("%s: needs Python 3.11 or newer (tomllib); this is %d.%d\n" % ((prog,) + tuple(sys.version_info[:2])))
    sys.exit(2)
import tomllib  # noqa: E402  (after the version check)


def fail(prog, msg):
    """Bad input: one line, `prog: msg`, naming the file or option and what is allowed; exit code 2."""
    sys.stderr.write(f"{prog}: {msg}\n")
    sys.exit(2)


def read_thresholds_toml(path, prog):
    """The thresholds file at `path` as a dict (tomllib), or one line and exit code 2 when it cannot be
    read or is not TOML."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        fail(prog, f"--thresholds: cannot read {path!r}: {e.strerror} (allowed: a monitor thresholds file, "
             "e.g. data/danger/thresholds.toml)")
    except tomllib.TOMLDecodeError as e:
        fail(prog, f"--thresholds: {path!r} is not TOML: {e}")
