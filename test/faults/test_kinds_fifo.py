#!/usr/bin/python3
"""test_kinds.py again, every fault kind on the pipeline firmware in FIFO
mode (test/firmware/pipeline_fifo.cpp): its reads of FIFO_COUNT and the
frames, its polling while the pulse is missing and its recovery after a
reset must meet the same bounds as the burst reads. (The sections of
test_kinds.py that name both firmwares run in its own pass only.)"""
import os
import runpy

os.environ["FAULT_FIRMWARE"] = "pipeline_fifo.elf"
runpy.run_path(os.path.join(os.path.dirname(os.path.abspath(__file__)), "test_kinds.py"), run_name="__main__")
