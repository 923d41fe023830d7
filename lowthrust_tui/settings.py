"""The user's settings: theme, recent files and the last folder used, in a small TOML file.

The file is ``$XDG_CONFIG_HOME/lowthrust/settings.toml`` (``~/.config/lowthrust/settings.toml``
when ``XDG_CONFIG_HOME`` is unset or not absolute). It is written atomically (a temp file
beside it, then ``os.replace``), so it is the old file or the new one, never a part. A
missing file means the defaults; a corrupt or unreadable one also means the defaults, with a
one-line warning for the app to show once: settings never stop the program. No Textual here.

>>> s = Settings()
>>> s.add_recent("/tmp/a.toml"); s.add_recent("/tmp/b.toml"); s.add_recent("/tmp/a.toml")
>>> s.recent
['/tmp/a.toml', '/tmp/b.toml']
"""

from __future__ import annotations

import contextlib
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["MAX_RECENT", "Settings", "config_dir", "load", "save", "settings_path"]

#: how many recent files are remembered
MAX_RECENT = 10
#: a settings file is a few hundred bytes; anything this big is not one
MAX_BYTES = 1_000_000


def config_dir() -> Path:
    """The program's config folder: ``$XDG_CONFIG_HOME/lowthrust`` or ``~/.config/lowthrust``."""
    base = os.environ.get("XDG_CONFIG_HOME", "")
    root = Path(base) if base and Path(base).is_absolute() else Path.home() / ".config"
    return root / "lowthrust"


def settings_path() -> Path:
    """The settings file (:func:`config_dir` / ``settings.toml``)."""
    return config_dir() / "settings.toml"


@dataclass
class Settings:
    """What the app remembers between runs.

    ``theme``: the Textual theme's name (None: the app's default); ``recent``: mission
    files opened or saved, newest first, at most :data:`MAX_RECENT`; ``last_folder``: the
    folder of the last file opened, saved or exported (None: the working directory).
    """

    theme: str | None = None
    recent: list[str] = field(default_factory=list)
    last_folder: str | None = None

    def add_recent(self, path: str | Path) -> None:
        """Put ``path`` (made absolute) first in :attr:`recent`, once."""
        text = str(Path(path).expanduser().absolute())
        self.recent = [text] + [p for p in self.recent if p != text][:MAX_RECENT - 1]

    def to_toml(self) -> dict:
        out: dict = {}
        if self.theme:
            out["theme"] = self.theme
        if self.last_folder:
            out["last_folder"] = self.last_folder
        out["recent"] = list(self.recent)
        return out


def _from_data(data: dict) -> tuple[Settings, list[str]]:
    """Settings from parsed TOML, skipping (and naming) entries of the wrong type."""
    settings, bad = Settings(), []
    theme, folder, recent = data.get("theme"), data.get("last_folder"), data.get("recent", [])
    if isinstance(theme, str) and theme:
        settings.theme = theme
    elif theme is not None:
        bad.append("theme")
    if isinstance(folder, str) and folder:
        settings.last_folder = folder
    elif folder is not None:
        bad.append("last_folder")
    if isinstance(recent, list):
        settings.recent = [p for p in recent if isinstance(p, str) and p][:MAX_RECENT]
    else:
        bad.append("recent")
    return settings, bad


def load(path: Path | None = None) -> tuple[Settings, str | None]:
    """The settings and a warning (None when all is well); never raises.

    >>> load(Path("/nonexistent/settings.toml"))
    (Settings(theme=None, recent=[], last_folder=None), None)
    """
    path = settings_path() if path is None else path
    try:
        with open(path, "rb") as handle:
            raw = handle.read(MAX_BYTES + 1)
    except FileNotFoundError:
        return Settings(), None
    except OSError as error:
        return Settings(), f"Settings not read ({path}: {error.strerror or error}); " \
                           "using the defaults."
    try:
        if len(raw) > MAX_BYTES:
            raise ValueError("larger than 1 MB")
        data = tomllib.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, ValueError, RecursionError) as error:
        return Settings(), f"Settings file {path} is not valid ({error}); using the defaults."
    settings, bad = _from_data(data)
    if bad:
        return settings, f"Settings file {path}: ignored {', '.join(bad)} (wrong type)."
    return settings, None


def save(settings: Settings, path: Path | None = None) -> str | None:
    """Write the settings atomically; a warning on failure (None when written). Never raises."""
    import tempfile

    import tomli_w

    path = settings_path() if path is None else path
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write("# lowthrust settings (written by the app; safe to delete)\n")
            handle.write(tomli_w.dumps(settings.to_toml()))
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
        return None
    except OSError as error:
        if tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
        return f"Settings not saved ({path}: {error.strerror or error})."
