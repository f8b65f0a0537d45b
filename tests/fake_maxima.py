#!/usr/bin/env python3
"""A stand-in for the maxima binary that misbehaves on cue, for the tests of backend failures.

It runs the real maxima and passes everything through, except that a request naming
  v_crash_maxima   makes it exit at once (a crash),
  v_hang_maxima    makes it stop answering (a hang),
  v_garbage_maxima makes it print garbage in place of Maxima's answers from then on.
With FAKE_MAXIMA_LOG set, it appends its pid to that file when it starts a session (to count the
processes that serve claims; `maxima --version`, which a run asks once for its report and cache key,
is not one).
"""

import os
import re
import shutil
import subprocess
import sys
import threading
import time

if os.environ.get("FAKE_MAXIMA_LOG") and "--version" not in sys.argv[1:]:
    with open(os.environ["FAKE_MAXIMA_LOG"], "a") as log:
        log.write(f"{os.getpid()}\n")

real = subprocess.Popen([shutil.which("maxima"), *sys.argv[1:]], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
mode = {"garbage": False}


def answers():
    for chunk in iter(lambda: real.stdout.read1(1 << 16), b""):
        if mode["garbage"]:
            # the answer's result line replaced by junk; the sentinels pass, so the reply ends but reads as garbage
            sys.stdout.buffer.write(re.sub(rb"@@CC-RESULT@@[^\n]*", b"\x00\x01 ?? not maxima output", chunk))
        else:
            sys.stdout.buffer.write(chunk)
        sys.stdout.buffer.flush()


threading.Thread(target=answers, daemon=True).start()
for line in sys.stdin.buffer:
    if b"v_crash_maxima" in line:
        real.kill()
        os._exit(3)
    if b"v_hang_maxima" in line:
        time.sleep(3600)
    if b"v_garbage_maxima" in line:
        mode["garbage"] = True
    real.stdin.write(line)
    real.stdin.flush()
real.stdin.close()
real.wait()
