"""The fmt and data chunks of a RIFF/WAVE file (the scripts' one WAV reader; standard library)."""
import struct
import sys


def read_wav_chunks(path):
    """(fmt, data): fmt = (tag, channels, rate, byte rate, block align, bits); data = raw bytes.

    Exits with a message naming the file when either chunk is missing."""
    b, i, fmt, data = open(path, "rb").read(), 12, None, None
    while i + 8 <= len(b):
        cid, n = b[i:i + 4], struct.unpack("<I", b[i + 4:i + 8])[0]
        if cid == b"fmt ":
            fmt = struct.unpack("<HHIIHH", b[i + 8:i + 24])
        elif cid == b"data":
            data = b[i + 8:i + 8 + n]
        i += 8 + n + (n & 1)
    if fmt is None or data is None:
        sys.exit(f"{path}: no fmt or data chunk (not a WAV file)")
    return fmt, data
