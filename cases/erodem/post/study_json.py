"""STUDY/study.json, the study manifest: the one module that writes it (for erodem.case.study and
the Snakefile's `manifest` rule) and reads it with the schema check (for report_study.load_study,
which erodem-report and erodem-penetration use). Content: docs/report.md.

"schema": "erodem.study", "schema_version": 1. A manifest without "schema_version" is version 1,
and so is one with the older "schema": "erodem-study/1" (the committed results were written
before the key existed); another schema or a newer version is refused with an error naming the
file.
"""
import json

from .errors import PostError

SCHEMA = "erodem.study"
SCHEMA_VERSION = 1
_LEGACY_SCHEMAS = ("erodem-study/1",)


def stamped(study):
    """The manifest dict with its schema keys first (a copy)."""
    body = {k: v for k, v in study.items() if k not in ("schema", "schema_version")}
    return {"schema": SCHEMA, "schema_version": SCHEMA_VERSION, **body}


def manifest_text(study):
    """study.json text of a manifest dict (erodem.case.study.expand's result)."""
    return json.dumps(stamped(study), indent=2) + "\n"


def read_manifest(path):
    """The manifest dict of `path` after the schema check; PostError naming the file otherwise."""
    try:
        with open(path, encoding="utf-8") as f:
            d = json.load(f)
    except FileNotFoundError:
        raise PostError(f"{path}: no study manifest (write study.json, schema {SCHEMA})") from None
    except (OSError, ValueError) as e:
        raise PostError(f"{path}: cannot read as JSON ({e})") from None
    if not isinstance(d, dict) or d.get("schema") not in (SCHEMA,) + _LEGACY_SCHEMAS:
        got = d.get("schema") if isinstance(d, dict) else type(d).__name__
        raise PostError(f"{path}: schema = {got!r}, expected {SCHEMA!r}")
    version = d.get("schema_version", 1)
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise PostError(f"{path}: schema_version = {version!r} is not a positive integer")
    if version > SCHEMA_VERSION:
        raise PostError(f"{path}: {SCHEMA} version {version} is newer than this erodem reads "
                        f"(up to {SCHEMA_VERSION}); update erodem")
    return d
