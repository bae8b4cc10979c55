// The root of f in [a, b] by regula falsi, Illinois variant (the retained end's value halved
// when the same end moves twice in a row, so convergence stays superlinear): the implicit
// hydraulic steps (wheel drive, MuJoCo's oil column) solve their load pressure with it.
// f(a) and f(b) must have opposite signs; stops when |f| < f_tol or the bracket is < 1e-14.
#pragma once

#include <cmath>

namespace mht::sim {

template <class F>
double illinois_root(const F& f, double a, double b, double fa, double fb, double f_tol) {
    int side = 0;
    double p = a;
    for (int i = 0; i < 60; ++i) {
        p = (a * fb - b * fa) / (fb - fa);
        const double fp = f(p);
        if (std::abs(fp) < f_tol || b - a < 1e-14) break;
        if ((fp < 0.0) == (fa < 0.0)) {  // same sign as f(a): the root lies in [p, b]
            a = p;
            fa = fp;
            if (side == -1) fb *= 0.5;
            side = -1;
        } else {
            b = p;
            fb = fp;
            if (side == 1) fa *= 0.5;
            side = 1;
        }
    }
    return p;
}

}  // namespace mht::sim
