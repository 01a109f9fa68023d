#include "measure/results.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace fs = std::filesystem;

namespace lc_measure {

std::string fmt(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string error_cell(double v, int decimals) {
    if (v == 0 || std::abs(v) >= 1) return fmt(v, decimals);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g", v);
    return buf;
}

namespace {

// s as one CSV field: quoted (quotes doubled) where it holds a comma or a quote.
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

void write_csv(const std::vector<Row>& rows, const fs::path& path) {
    std::ofstream out(path);
    out << "effect,technique,setting,ms_median,ms_min,ms_max,ratio,baseline,mean_err,p99_err,ratio_min,ratio_max,"
           "repeats,label,plot\n";
    for (const Row& r : rows) {
        out << csv_field(r.effect) << ',' << csv_field(r.technique) << ',' << csv_field(r.setting) << ',';
        if (r.timed)
            out << fmt(r.ms_median) << ',' << fmt(r.ms_min) << ',' << fmt(r.ms_max) << ',' << fmt(r.ratio) << ','
                << csv_field(r.baseline) << ',';
        else
            out << ",,,,,";
        if (r.has_error)
            out << error_cell(r.mean_err, 3) << ',' << error_cell(r.p99_err, 3);
        else
            out << ',';
        out << ',';
        if (r.timed)
            out << fmt(r.ratio_min) << ',' << fmt(r.ratio_max) << ',' << r.ms.size();
        else
            out << ",,";
        const char* plot = r.plot == OnPlot::kFront ? "front" : r.plot == OnPlot::kPoint ? "point" : "";
        out << ',' << csv_field(r.label) << ',' << (r.has_error ? plot : "") << '\n';
    }
}

std::string draw_plots(const fs::path& out, const std::string& caption) {
    const std::string unsafe = "'\\";
    std::string safe_caption;
    for (char ch : caption)
        if (unsafe.find(ch) == std::string::npos) safe_caption += ch;  // it goes into a shell command
    std::string why = "no python3";
    for (const char* python : {LC_SYSTEM_PYTHON3, "python3"}) {
        if (!*python || std::strstr(python, "NOTFOUND")) continue;
        const std::string cmd = "'" + std::string(python) + "' '" + LC_PLOT_SCRIPT + "' '" +
                                (out / "summary.csv").string() + "' '" + out.string() + "' --caption '" + safe_caption +
                                "'";
        const int status = std::system(cmd.c_str());
        if (status == 0) return "";
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        why = std::string(python) + (code == 3 ? ": no matplotlib (Debian: python3-matplotlib)"
                                               : ": plot_results.py failed (exit status " + std::to_string(code) + ")");
    }
    return why;
}

}  // namespace lc_measure
