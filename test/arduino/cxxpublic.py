"""Public member functions of a C++ class, from its header text: enough C++
for this library's headers (no templates, no nested classes)."""
import re


def strip(text):
    """Comments and string/char literals out, newlines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            out.append("\n" * text.count("\n", i, n if j < 0 else j))
            i = n if j < 0 else j + 2
        elif text[i] in "\"'":
            q, j = text[i], i + 1
            while j < n and text[j] != q:
                j += 2 if text[j] == "\\" else 1
            out.append(q + q)
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def public_methods(text, cls):
    """Names of the public member functions of class `cls` (constructors and
    destructors left out), or None when the class is not in the text."""
    text = strip(text)
    m = re.search(r"\bclass\s+%s\b[^;{]*\{" % re.escape(cls), text)
    if not m:
        return None
    i, n = m.end(), len(text)
    access, buf, names = "private", "", []

    def statement(s):
        if access != "public":
            return
        # GNU attributes (__attribute__((always_inline))) are not names.
        s = re.sub(r"__attribute__\s*\(\((?:[^()]|\([^()]*\))*\)\)", " ", s)
        f = re.search(r"(~?\b\w+)\s*\(", s)
        if f and f.group(1).lstrip("~") != cls and f.group(1) not in ("if", "while", "for", "switch", "return"):
            names.append(f.group(1))

    while i < n:
        c = text[i]
        if c == "}":
            break                      # end of the class
        if c == "{":                   # an inline body: skip it whole
            statement(buf)
            buf, depth = "", 1
            i += 1
            while i < n and depth:
                depth += {"{": 1, "}": -1}.get(text[i], 0)
                i += 1
            continue
        if c == ";":
            statement(buf)
            buf = ""
        else:
            buf += c
            a = re.fullmatch(r"\s*(public|private|protected)\s*:", buf)
            if a:
                access, buf = a.group(1), ""
        i += 1
    return sorted(set(names))
