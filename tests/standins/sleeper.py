#!/usr/bin/env python3
"""A stand-in tool that hangs: sleeps far longer than any test's timeout, in a child process
too (so that only killing the whole process group ends it). Any arguments are ignored."""
import subprocess
import sys
import time

child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(300)"])
time.sleep(300)
child.wait()
