#!/usr/bin/python3
"""Run the two libFuzzer targets (mk/fuzz.mk) for a bounded number of inputs
each, from a small seed corpus written here: gc-eval's row parser and the
simulator's scenario reader. A crash, a sanitizer report or a broken
invariant of the harness (see test/fuzz/*.c*) ends the run with a non-zero
status and the input saved under build/test-tmp/fuzz-artifacts/."""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import BUILD, check, finish, run, tmp  # noqa: E402

RUNS = 20000
SEEDS = {
    "fuzz_gc_eval": [
        "ax,ay,az,alpha_deg,beta_deg,mu_deg\n0,0,16384,0,0,0\n",
        "-100,200,16000,12.5,-30,0\n32767,-32768,0,179.999,-90,45.25\n",
        " 1 ,\t2, 3 ,0.5,-0.5,360\r\n",
        "1,2,3,4,5\n1,2,3,4,5,6,7\n+5,-0,00012,-.5,1.,x\n",
    ],
    "fuzz_scenario": [
        "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n",
        "#! noise datasheet\n#! seed 7\n#! accel_bias_g 0.02 -0.03 0.05\n#! gyro_bias_dps 1.2 -0.7 0.4\n"
        "#! temp_c 25\n#! whoami 0x68\n#! fault 1.0 1.5 freeze\n#! fault 2 3 spikes 20\n"
        "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n2,30,0,0,0,0,0\n4,30,-20,45,0.2,0,0\n",
        "# comment\r\nt,ax,ay,az,roll,pitch,yaw\r\n0,0,0,0,0,0,0 # end\r\n1.5,0,0,1e-3,10,-10,5\r\n",
        "#! fault 0 1 whoami 0x98\n#! fault 1 2 no_int\n#! fault 0.5 0.6 reset\nt,roll,pitch,yaw,ax,ay,az\n0,1,2,3,0,0,0\n",
    ],
}

art = tmp("fuzz-artifacts") + "/"
os.makedirs(art, exist_ok=True)
for target, seeds in SEEDS.items():
    exe = os.path.join(BUILD, "fuzz", target)
    if not check(target + ": built", os.access(exe, os.X_OK), "%s missing (make fuzz)" % exe):
        continue
    corpus = tmp("fuzz-corpus-" + target)
    shutil.rmtree(corpus, ignore_errors=True)
    os.makedirs(corpus)
    for i, text in enumerate(seeds):
        with open(os.path.join(corpus, "seed%d" % i), "w") as f:
            f.write(text)
    rc, out, err = run([exe, "-runs=%d" % RUNS, "-seed=1", "-max_len=1024", "-timeout=10",
                        "-rss_limit_mb=1024", "-artifact_prefix=" + art, corpus], timeout=300)
    done = "Done %d runs" % RUNS in err
    check(target + ": %d inputs without a crash or a broken invariant" % RUNS, rc == 0 and done,
          "rc=%d, last output: %s" % (rc, err[-800:]))
    # The seeds themselves are read back as the harness sees them (a seed
    # that no longer parses would make the run meaningless).
    rc, out, err = run([exe, "-runs=0", corpus], timeout=60)
    check(target + ": seed corpus runs clean", rc == 0, "rc=%d %s" % (rc, err[-300:]))
finish()
