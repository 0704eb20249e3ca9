#!/usr/bin/env python3
"""Packs a test FMU: pack_fmu.py OUT.fmu ENTRY=FILE ... writes a zip archive
with each FILE stored under the entry name ENTRY, exactly as given (so that the
malformed corpus can hold an entry named ../x or /tmp/x; Python's zipfile
writes such names unchanged, though its own extraction would clean them)."""
import sys
import zipfile


def main():
    out = sys.argv[1]
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for pair in sys.argv[2:]:
            entry, _, source = pair.partition("=")
            info = zipfile.ZipInfo(entry)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            with open(source, "rb") as f:
                z.writestr(info, f.read())


if __name__ == "__main__":
    main()
