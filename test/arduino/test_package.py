#!/usr/bin/python3
"""library.properties per the Arduino library specification 1.5, and
keywords.txt against the public headers.

library.properties: every required field once (name, version, author,
maintainer, sentence, paragraph, category, url, architectures), the values
this library needs (name MPU6050Gravity, semver version, category Sensors from
the specification's list, architectures avr, includes MPU6050Gravity.h that
exists in src/, dot_a_linkage=true), no unknown field.
keywords.txt: lines NAME<TAB>KEYWORD1|KEYWORD2|LITERAL1; every KEYWORD2 is a
function declared in a public header; every public method of MPU6050Gravity,
MPU6050Device and MPU6050Wire is a KEYWORD2; every KEYWORD1 is a type and
every LITERAL1 a constant defined in a header (or a setting a header
tests with #ifdef, for the sketch to define).
"""
import glob
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from testlib import check, finish, ROOT  # noqa: E402
from cxxpublic import public_methods, strip  # noqa: E402

# ---- library.properties ----------------------------------------------------
REQUIRED = ["name", "version", "author", "maintainer", "sentence", "paragraph", "category", "url", "architectures"]
OPTIONAL = ["depends", "dot_a_linkage", "includes", "precompiled", "ldflags", "license"]
CATEGORIES = ["Display", "Communication", "Signal Input/Output", "Sensors", "Device Control", "Timing",
              "Data Storage", "Data Processing", "Other"]
props = {}
dups = []
badlines = []
with open(os.path.join(ROOT, "library.properties"), encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        line = line.rstrip("\n")
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if "=" not in line:
            badlines.append("library.properties:%d: %r" % (n, line))
            continue
        k, v = line.split("=", 1)
        if k in props:
            dups.append(k)
        props[k] = v
check("properties_syntax", not badlines, "lines without key=value: %s" % badlines)
check("properties_no_duplicate", not dups, "fields given twice: %s" % dups)
missing = [k for k in REQUIRED if not props.get(k, "").strip()]
check("properties_required", not missing, "missing or empty: %s" % missing)
unknown = [k for k in props if k not in REQUIRED + OPTIONAL]
check("properties_known_fields", not unknown, "fields not in the 1.5 specification: %s" % unknown)
check("properties_name", props.get("name") == "MPU6050Gravity", "name=%r" % props.get("name"))
check("properties_version_semver", re.fullmatch(r"(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)", props.get("version", "")) is not None,
      "version=%r is not MAJOR.MINOR.PATCH" % props.get("version"))
check("properties_category", props.get("category") == "Sensors" and props.get("category") in CATEGORIES,
      "category=%r, want Sensors" % props.get("category"))
check("properties_architectures", props.get("architectures") == "avr", "architectures=%r" % props.get("architectures"))
check("properties_url", re.fullmatch(r"https?://[^\s/]+(/\S*)?", props.get("url", "")) is not None, "url=%r" % props.get("url"))
inc = [x.strip() for x in props.get("includes", "").split(",") if x.strip()]
check("properties_includes", inc == ["MPU6050Gravity.h"] and os.path.isfile(os.path.join(ROOT, "src", "MPU6050Gravity.h")),
      "includes=%r, want MPU6050Gravity.h present in src/" % props.get("includes"))
check("properties_dot_a_linkage", props.get("dot_a_linkage") == "true", "dot_a_linkage=%r" % props.get("dot_a_linkage"))
check("properties_sentence_short", 0 < len(props.get("sentence", "")) <= 200, "sentence of %d characters" % len(props.get("sentence", "")))
check("properties_paragraph_adds", props.get("paragraph", "") and not props["paragraph"].startswith(props.get("sentence", "")),
      "the IDE shows sentence then paragraph: the paragraph must not repeat the sentence")
# The version the changelog describes.
chl = open(os.path.join(ROOT, "CHANGELOG.md"), encoding="utf-8").read()
check("changelog_has_version", "## [%s]" % props.get("version") in chl,
      "CHANGELOG.md has no '## [%s]' section" % props.get("version"))

# ---- keywords.txt ----------------------------------------------------------
headers = sorted(glob.glob(os.path.join(ROOT, "src", "*.h")) + glob.glob(os.path.join(ROOT, "src", "*", "*.h")))
code = "\n".join(strip(open(h, encoding="utf-8").read()) for h in headers)
kw = {}
bad = []
for n, line in enumerate(open(os.path.join(ROOT, "keywords.txt"), encoding="utf-8"), 1):
    line = line.rstrip("\n")
    if not line or line.startswith("#"):
        continue
    f = line.split("\t")
    if len(f) != 2 or f[1] not in ("KEYWORD1", "KEYWORD2", "LITERAL1") or not re.fullmatch(r"\w+", f[0]):
        bad.append("keywords.txt:%d: %r" % (n, line))
        continue
    if f[0] in kw:
        bad.append("keywords.txt:%d: %s listed twice" % (n, f[0]))
    kw[f[0]] = f[1]
check("keywords_syntax", not bad, "; ".join(bad[:5]))
k1 = [k for k, v in kw.items() if v == "KEYWORD1"]
k2 = [k for k, v in kw.items() if v == "KEYWORD2"]
l1 = [k for k, v in kw.items() if v == "LITERAL1"]
notfn = [k for k in k2 if not re.search(r"\b%s\s*\(" % k, code)]
check("keywords2_declared", k2 and not notfn, "KEYWORD2 not declared as a function in src/*.h: %s" % notfn)
nottype = [k for k in k1 if not re.search(r"\b(class|struct|enum\s+class|enum|typedef[^;]*)\s*%s\b" % k, code)]
check("keywords1_types", k1 and not nottype, "KEYWORD1 not a class/struct/enum in src/*.h: %s" % nottype)
# A constant, or a setting the sketch defines and a header tests
# (#ifdef MPU6050_ATTACH_INTERRUPT).
notconst = [k for k in l1 if not re.search(r"(#define\s+%s\b|\bconst\s+\w+\s+%s\s*=|#ifn?def\s+%s\b)" % (k, k, k),
                                           code)]
check("literal1_constants", l1 and not notconst,
      "LITERAL1 not a #define, constant or #ifdef-tested setting in src/*.h: %s" % notconst)
for cls, hdr in (("MPU6050Gravity", "pipeline.h"), ("MPU6050Device", "mpu6050.h"), ("MPU6050Wire", "wire_transport.h")):
    methods = public_methods(open(os.path.join(ROOT, "src", "mpu6050gravity", hdr), encoding="utf-8").read(), cls)
    check("keywords_class_%s" % cls, kw.get(cls) == "KEYWORD1", "%s is not a KEYWORD1" % cls)
    if check("public_methods_%s_found" % cls, methods, "no public method of %s parsed from %s" % (cls, hdr)):
        absent = [m for m in methods if kw.get(m) != "KEYWORD2"]
        check("keywords_methods_%s" % cls, not absent, "public methods of %s missing as KEYWORD2: %s" % (cls, absent))
# The parser itself on a small class: public methods in, private and the
# constructor out.
probe = "class P { public: P(); int a() const { return 1; } void b(int x);\n private: void c(); public: static int d(); };"
check("parser_probe", public_methods(probe, "P") == ["a", "b", "d"], "parser gives %r" % public_methods(probe, "P"))
finish()
