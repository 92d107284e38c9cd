// libFuzzer target: the row parser of gc-eval (tools/gc_eval.cpp), then the
// compensation in both modes on every row it accepts.
//
// The tool's source is compiled into this file (its main() renamed, its
// error messages sent to a counting sink so the fuzzer's own output stays
// readable). Input: text, split into lines as gc-eval does (LF, optional
// CR). Checks on top of the sanitizers: an accepted row has six fields whose
// counts read back (strtol) as the values parsed; a refused row gets one
// message "gc-eval: line N: what" naming its line.
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <string>
#include <vector>

static FILE *gcFuzzSink;
#undef stderr
#define stderr gcFuzzSink
#define main gc_eval_main
#include "../../tools/gc_eval.cpp"
#undef main
#undef stderr

static std::string sinkText;

static ssize_t sinkWrite(void *, const char *buf, size_t n)
{
    sinkText.append(buf, n);
    return (ssize_t)n;
}

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    cookie_io_functions_t io = {nullptr, sinkWrite, nullptr, nullptr};
    gcFuzzSink = fopencookie(nullptr, "w", io);
    if (!gcFuzzSink) abort();
    setvbuf(gcFuzzSink, nullptr, _IONBF, 0);   // every message counted at once
    return 0;
}

static std::string trimmed(const std::string &s)
{
    std::string t = s;
    trim(t);
    return t;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    std::string text(reinterpret_cast<const char *>(data), size);
    size_t pos = 0;
    long lineNo = 0;
    while (pos <= text.size() && lineNo < 64) {
        size_t nl = text.find('\n', pos);
        std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
        pos = nl == std::string::npos ? text.size() + 1 : nl + 1;
        ++lineNo;
        if (!line.empty() && line[line.size() - 1] == '\r') line.erase(line.size() - 1);
        if (line.empty()) continue;
        int16_t a[3];
        bangle_t ang[3];
        sinkText.clear();
        if (!parseRow(lineNo, line, a, ang)) {
            // Refused with one message naming the line: "gc-eval: line N: what\n".
            char want[48];
            snprintf(want, sizeof want, "gc-eval: line %ld: ", lineNo);
            const size_t n = strlen(want);
            if (sinkText.compare(0, n, want) != 0 || sinkText.size() <= n + 1 ||
                sinkText[sinkText.size() - 1] != '\n')
                abort();
            continue;
        }
        // Accepted: six fields, the counts exactly the decimal integers written.
        std::vector<std::string> f;
        size_t s = 0;
        for (;;) {
            const size_t c = line.find(',', s);
            f.push_back(line.substr(s, c == std::string::npos ? std::string::npos : c - s));
            if (c == std::string::npos) break;
            s = c + 1;
        }
        if (f.size() != 6) abort();
        for (int i = 0; i < 3; ++i) {
            const std::string v = trimmed(f[i]);
            char *end = nullptr;
            const long x = strtol(v.c_str(), &end, 10);
            if (v.empty() || *end != '\0' || x != a[i]) abort();
        }
        GcResult r;
        gcCompensate(r, GcMode::Paper, a[0], a[1], a[2], ang[0], ang[1], ang[2], 16384);
        gcCompensate(r, GcMode::Exact, a[0], a[1], a[2], ang[0], ang[1], ang[2], 16384);
    }
    return 0;
}
