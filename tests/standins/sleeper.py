#!/usr/bin/env python3
"""A stand-in tool that hangs: sleeps far longer than any test's timeout, in a child process
too (so that only killing the whole process group ends it). The arguments are ignored but
passed on to the child's command line, so that a test can look for leftover processes by a tag
it put there."""
import subprocess
import sys
import time

child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(300)"] + sys.argv[1:])
time.sleep(300)
child.wait()
