// gc-eval: run the fixed-point gravity compensation on CSV rows from stdin.
//
//   build/gc-eval [--mode paper|exact] < rows.csv
//
// Input rows: ax,ay,az,alpha_deg,beta_deg,mu_deg (counts as int16 integers;
// angles in degrees, decimals allowed, e.g. -12.5). An optional first line
// "ax,ay,az,alpha_deg,beta_deg,mu_deg" is a header. Output rows:
// x_sum,y_sum,z_sum,flags (counts; flags = the GC_* bits of compensation.h,
// decimal), one per input row, printed only when every row was read.
//
// Degrees to binary angle: round(deg * 65536 / 360) to the nearest integer,
// halves away from zero, computed exactly from the decimal digits (no
// floating point), then taken modulo one turn (65536). The AVR identity test
// generates its inputs with the same rule.
//
// Errors (exit status 1, nothing on stdout): "gc-eval: line N: <what>" for a
// wrong number of fields, an empty field, a non-number, trailing junk, a
// count outside int16, an angle with too many digits. Bad options: exit 2.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <string>
#include <vector>
#include "mpu6050gravity/compensation.h"

static const char *kHeader = "ax,ay,az,alpha_deg,beta_deg,mu_deg";

static void trim(std::string &s)
{
    size_t a = 0, b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
    s = s.substr(a, b - a);
}

// Parse an optionally signed decimal "[-+]digits[.digits]" into sign, digits
// as an integer and the number of decimals. Returns an error text or NULL.
static const char *parseDecimal(const std::string &f, bool allowDecimals, bool &neg,
                                unsigned long long &mant, int &decimals)
{
    if (f.empty()) return "empty field";
    size_t i = 0;
    neg = false;
    if (f[i] == '-' || f[i] == '+') { neg = f[i] == '-'; ++i; }
    mant = 0;
    decimals = 0;
    int digits = 0;
    bool dot = false;
    for (; i < f.size(); ++i) {
        const char c = f[i];
        if (c >= '0' && c <= '9') {
            if (++digits > 18) return "too many digits";
            mant = mant * 10 + (unsigned)(c - '0');
            if (dot) ++decimals;
        } else if (c == '.' && !dot && allowDecimals) {
            dot = true;
        } else {
            return digits ? "trailing junk after the number" : "not a number";
        }
    }
    if (digits == 0) return "not a number";
    if (dot && decimals == 0) return "no digit after the decimal point";
    return NULL;
}

static bool fail(long line, const std::string &what)
{
    fprintf(stderr, "gc-eval: line %ld: %s\n", line, what.c_str());
    return false;
}

static bool parseCount(long line, int col, const std::string &f, int16_t &out)
{
    bool neg;
    unsigned long long m;
    int d;
    const char *err = parseDecimal(f, false, neg, m, d);
    char buf[160];
    if (err) {
        snprintf(buf, sizeof buf, "field %d ('%s'): %s (counts are integers)", col, f.c_str(), err);
        return fail(line, buf);
    }
    if ((!neg && m > 32767ULL) || (neg && m > 32768ULL)) {
        snprintf(buf, sizeof buf, "field %d ('%s'): count outside int16 [-32768, 32767]", col, f.c_str());
        return fail(line, buf);
    }
    out = (int16_t)(neg ? -(long long)m : (long long)m);
    return true;
}

static bool parseAngle(long line, int col, const std::string &f, bangle_t &out)
{
    bool neg;
    unsigned long long m;
    int d;
    const char *err = parseDecimal(f, true, neg, m, d);
    char buf[160];
    if (err) {
        snprintf(buf, sizeof buf, "field %d ('%s'): %s", col, f.c_str(), err);
        return fail(line, buf);
    }
    // |deg| * 65536 / 360 = m * 8192 / (45 * 10^d), rounded half away from zero.
    unsigned __int128 den = 45;
    for (int i = 0; i < d; ++i) den *= 10;
    const unsigned __int128 num = (unsigned __int128)m * 8192;
    const unsigned __int128 q = (2 * num + den) / (2 * den);
    uint16_t u = (uint16_t)(unsigned)(q & 0xFFFF);
    if (neg) u = (uint16_t)(0u - u);
    out = (bangle_t)u;
    return true;
}

// One data row "ax,ay,az,alpha_deg,beta_deg,mu_deg" (no line end): the three
// counts and the three binary angles, or false after printing
// "gc-eval: line N: <what>" on stderr.
static bool parseRow(long lineNo, const std::string &line, int16_t a[3], bangle_t ang[3])
{
    std::vector<std::string> fields;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (fields.size() != 6) {
        char buf[96];
        snprintf(buf, sizeof buf, "%zu fields, expected 6 (ax,ay,az,alpha_deg,beta_deg,mu_deg)",
                 fields.size());
        return fail(lineNo, buf);
    }
    for (auto &f : fields) trim(f);
    for (int i = 0; i < 3; ++i)
        if (!parseCount(lineNo, i + 1, fields[i], a[i])) return false;
    for (int i = 0; i < 3; ++i)
        if (!parseAngle(lineNo, i + 4, fields[i + 3], ang[i])) return false;
    return true;
}

int main(int argc, char **argv)
{
    GcMode mode = GcMode::Paper;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--mode") && i + 1 < argc) {
            const char *m = argv[++i];
            if (!strcmp(m, "paper")) mode = GcMode::Paper;
            else if (!strcmp(m, "exact")) mode = GcMode::Exact;
            else {
                fprintf(stderr, "gc-eval: --mode '%s': expected paper or exact\n", m);
                return 2;
            }
        } else if (!strcmp(argv[i], "--help")) {
            fprintf(stderr, "usage: gc-eval [--mode paper|exact] < ax,ay,az,alpha_deg,beta_deg,mu_deg rows\n");
            return 0;
        } else {
            fprintf(stderr, "gc-eval: unknown argument '%s'\nusage: gc-eval [--mode paper|exact]\n", argv[i]);
            return 2;
        }
    }

    std::string out;
    std::string line;
    long lineNo = 0;
    int c;
    bool more = true;
    while (more) {
        line.clear();
        while ((c = getchar()) != EOF && c != '\n') line += (char)c;
        if (c == EOF) {
            more = false;
            if (line.empty()) break;   // no final line after the last newline
        }
        ++lineNo;
        if (!line.empty() && line[line.size() - 1] == '\r') line.erase(line.size() - 1);
        if (lineNo == 1) {
            std::string h = line;
            trim(h);
            if (h == kHeader) continue;
        }
        if (line.empty()) return fail(lineNo, "empty line") ? 0 : 1;
        int16_t a[3];
        bangle_t ang[3];
        if (!parseRow(lineNo, line, a, ang)) return 1;
        GcResult r;
        const uint8_t flags = gcCompensate(r, mode, a[0], a[1], a[2], ang[0], ang[1], ang[2], 16384);
        char buf[96];
        snprintf(buf, sizeof buf, "%ld,%ld,%ld,%u\n", (long)r.sum.x, (long)r.sum.y, (long)r.sum.z,
                 (unsigned)(flags & GC_CLAMPED));
        out += buf;
    }
    fputs(out.c_str(), stdout);
    return 0;
}
