#!/usr/bin/env python3
"""Packs a test FMU: pack_fmu.py OUT.fmu ENTRY=SOURCE ... writes a zip archive
with each SOURCE stored under the entry name ENTRY, exactly as given (so that
the malformed corpus can hold an entry named ../x or /tmp/x; Python's zipfile
writes such names unchanged, though its own extraction would clean them).

SOURCE is a file, or zeros:N for N zero bytes, or zeros:N:declare:D for N zero
bytes whose headers (local and central) are patched to declare D bytes: the
corpus's zip bombs (a huge declared size; a small one that the data exceeds)."""
import struct
import sys
import zipfile


def patch_declared_size(out, entry, declared):
    with open(out, "r+b") as f:
        data = bytearray(f.read())
        # Local header: uncompressed size at offset 22.
        info = zipfile.ZipFile(out).getinfo(entry)
        struct.pack_into("<I", data, info.header_offset + 22, declared)
        # Central directory: walk it from the end-of-central-directory record.
        eocd = data.rindex(b"PK\x05\x06")
        count, _, start = struct.unpack_from("<HII", data, eocd + 10)
        p = start
        for _ in range(count):
            name_len, extra_len, comment_len = struct.unpack_from("<HHH", data, p + 28)
            if data[p + 46:p + 46 + name_len].decode() == entry:
                struct.pack_into("<I", data, p + 24, declared)
            p += 46 + name_len + extra_len + comment_len
        f.seek(0)
        f.write(data)


def main():
    out = sys.argv[1]
    patches = []
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for pair in sys.argv[2:]:
            entry, _, source = pair.partition("=")
            info = zipfile.ZipInfo(entry)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            if source.startswith("zeros:"):
                parts = source.split(":")
                z.writestr(info, bytes(int(parts[1])))
                if len(parts) == 4 and parts[2] == "declare":
                    patches.append((entry, int(parts[3])))
            else:
                with open(source, "rb") as f:
                    z.writestr(info, f.read())
    for entry, declared in patches:
        patch_declared_size(out, entry, declared)


if __name__ == "__main__":
    main()
