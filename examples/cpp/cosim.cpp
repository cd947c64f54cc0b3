// A minimal FMI 2.0 co-simulation master for railride in C++17: a frequency sweep.
//
// For each frequency the coach runs at SPEED over a harmonic rail of that frequency
// (wavelength V / f); the master sets the four axle heights track.eta_1..4 (axle j is
// d_j ahead of the carbody centre) every step and, after the start-up transient,
// prints the rms of the weighted accelerations comfort.aw_C/_B1/_B2 over a whole number
// of periods: the steady-state W_ab-weighted response to a 1 mm rail.
//
// Build (the FMI 2.0 headers ship with fmpy, in <site-packages>/fmpy/c-code):
//   g++ -std=c++17 -Wall -Wextra -Werror -pedantic -I<fmpy>/c-code -Iinclude
//       examples/cpp/cosim.cpp -o cosim_cpp -ldl
// Run on an unpacked FMU (unzip target/fmu/railride.fmu -d railride):
//   ./cosim_cpp railride [SPEED_KMH [F1 F2 ...]]
//
// The function pointer types come from the generated header (decltype of its
// declarations); value references, the GUID and the axle geometry from the FMU's
// modelDescription.xml.

#include <dlfcn.h>

#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

extern "C" {
#include "fmi2Functions.h"
#include "railride.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// The generated declarations have the standard's types.
static_assert(std::is_same_v<decltype(&fmi2DoStep), fmi2DoStepTYPE *>);
static_assert(std::is_same_v<decltype(&fmi2Instantiate), fmi2InstantiateTYPE *>);

void logger(fmi2ComponentEnvironment, fmi2String name, fmi2Status status, fmi2String category,
            fmi2String message, ...) {
    char text[1024];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
    std::fprintf(stderr, "[%s] %s (%d): %s\n", name ? name : "?", category,
                 static_cast<int>(status), text);
}

// The few facts a master needs from modelDescription.xml (a plain text search).
class ModelDescription {
  public:
    explicit ModelDescription(const std::string &path) {
        std::ifstream in(path);
        if (!in) throw std::runtime_error("cannot read " + path);
        std::ostringstream text;
        text << in.rdbuf();
        xml_ = text.str();
    }
    std::string guid() const { return attribute(xml_.find("<fmiModelDescription"), "guid"); }
    fmi2ValueReference vr(const std::string &name) const {
        return static_cast<fmi2ValueReference>(std::stoul(attribute(element(name), "valueReference")));
    }
    double start(const std::string &name) const {
        // The start value sits on the <Real> child of the ScalarVariable.
        return std::stod(attribute(xml_.find("<Real", element(name)), "start"));
    }

  private:
    std::size_t element(const std::string &name) const {
        const auto at = xml_.find("name=\"" + name + "\"");
        if (at == std::string::npos) throw std::runtime_error("no variable " + name);
        return xml_.rfind('<', at);
    }
    std::string attribute(std::size_t element, const std::string &attr) const {
        const auto end = xml_.find('>', element);
        const auto at = xml_.find(" " + attr + "=\"", element);
        if (element == std::string::npos || at == std::string::npos || at > end)
            throw std::runtime_error("modelDescription.xml lacks " + attr);
        const auto begin = at + attr.size() + 3;
        return xml_.substr(begin, xml_.find('"', begin) - begin);
    }
    std::string xml_;
};

// The FMU's shared library, closed when it goes out of scope.
class Library {
  public:
    explicit Library(const std::string &path) : handle_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL), &dlclose) {
        if (!handle_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
    }
    template <typename F> F get(const char *name) const {
        void *symbol = dlsym(handle_.get(), name);
        if (!symbol) throw std::runtime_error(std::string("the library lacks ") + name);
        return reinterpret_cast<F>(symbol);
    }

  private:
    std::unique_ptr<void, int (*)(void *)> handle_;
};

// Loads fmi2Xxx as a pointer of the generated declaration's type (decltype does not
// evaluate its operand, so the program does not link against the symbols).
#define FMI(name) const auto name##_ = lib.get<decltype(&name)>(#name)

void check(fmi2Status status, const char *what) {
    if (status != fmi2OK) throw std::runtime_error(std::string(what) + " failed");
}

}  // namespace

int main(int argc, char **argv) try {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s UNPACKED_FMU_DIR [SPEED_KMH [F1 F2 ...]]\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    const double speed = (argc > 2 ? std::atof(argv[2]) : 200.0) / 3.6;  // m/s
    std::vector<double> frequencies;
    for (int i = 3; i < argc; ++i) frequencies.push_back(std::atof(argv[i]));
    if (frequencies.empty()) frequencies = {1.0, 2.0, 4.0, 8.0};
    constexpr double amplitude = 1e-3, step = 1e-3, settle = 5.0, record = 5.0;

    const ModelDescription md(dir + "/modelDescription.xml");
    const double a_c = 0.5 * md.start("geometry.pivot_spacing");
    const double a_b = 0.5 * md.start("geometry.wheelbase");
    const std::array<double, 4> d{a_c + a_b, a_c - a_b, -(a_c - a_b), -(a_c + a_b)};
    const std::array<fmi2ValueReference, 4> vr_eta{md.vr("track.eta_1"), md.vr("track.eta_2"),
                                                   md.vr("track.eta_3"), md.vr("track.eta_4")};
    const std::array<fmi2ValueReference, 3> vr_aw{md.vr("comfort.aw_C"), md.vr("comfort.aw_B1"),
                                                  md.vr("comfort.aw_B2")};
    const std::string guid = md.guid(), resources = "file://" + dir + "/resources";

    const Library lib(dir + "/binaries/linux64/railride.so");
    FMI(fmi2Instantiate);
    FMI(fmi2FreeInstance);
    FMI(fmi2SetupExperiment);
    FMI(fmi2EnterInitializationMode);
    FMI(fmi2ExitInitializationMode);
    FMI(fmi2SetReal);
    FMI(fmi2GetReal);
    FMI(fmi2DoStep);
    FMI(fmi2Terminate);
    const fmi2CallbackFunctions callbacks{logger, std::calloc, std::free, nullptr, nullptr};

    std::printf("speed %.1f km/h, rail amplitude %g m\n", speed * 3.6, amplitude);
    std::printf("f_hz rms_aw_C rms_aw_B1 rms_aw_B2 [m/s^2]\n");
    for (const double f : frequencies) {
        // One instance per frequency, freed however the run ends.
        std::unique_ptr<void, decltype(fmi2FreeInstance_)> c(
            fmi2Instantiate_("sweep", fmi2CoSimulation, guid.c_str(), resources.c_str(),
                             &callbacks, fmi2False, fmi2False),
            fmi2FreeInstance_);
        if (!c) throw std::runtime_error("fmi2Instantiate failed");
        check(fmi2SetupExperiment_(c.get(), fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
        check(fmi2EnterInitializationMode_(c.get()), "fmi2EnterInitializationMode");
        std::array<double, 3> sum_sq{};
        long samples = 0;
        const long steps = std::lround((settle + record) / step);
        const long settle_steps = std::lround(settle / step);
        for (long k = 0; k < steps; ++k) {
            const double t = static_cast<double>(k) * step;
            std::array<double, 4> eta{};
            for (std::size_t j = 0; j < 4; ++j)
                eta[j] = amplitude * std::cos(2.0 * kPi * f * (t + d[j] / speed));
            check(fmi2SetReal_(c.get(), vr_eta.data(), vr_eta.size(), eta.data()), "fmi2SetReal");
            if (k == 0) check(fmi2ExitInitializationMode_(c.get()), "fmi2ExitInitializationMode");
            check(fmi2DoStep_(c.get(), t, step, fmi2True), "fmi2DoStep");
            std::array<double, 3> aw{};
            check(fmi2GetReal_(c.get(), vr_aw.data(), vr_aw.size(), aw.data()), "fmi2GetReal");
            if (k + 1 > settle_steps) {
                for (std::size_t p = 0; p < 3; ++p) sum_sq[p] += aw[p] * aw[p];
                ++samples;
            }
        }
        check(fmi2Terminate_(c.get()), "fmi2Terminate");
        std::printf("%g", f);
        for (const double s : sum_sq) std::printf(" %.9e", std::sqrt(s / static_cast<double>(samples)));
        std::printf("\n");
    }
    return 0;
} catch (const std::exception &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
}
