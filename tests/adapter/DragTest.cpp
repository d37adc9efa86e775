// Di Felice drag against values computed by hand from the seed's eqs. (3)-(5) in the plain
// form F = (pi/8) C_d rho d^2 u^2 n^(1-chi) (scripted separately, not with this code):
// d = 1 mm, rho_f = 1000 kg/m^3, mu = 1e-3 Pa s, Re_p = n rho d u / mu.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/drag.hpp"
#include "soilcfd/formulation.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {
namespace {

struct HandValue { double n, slip, Re, beta; };

const HandValue kHand[] = {
    {0.35, 2.8571428571428568e-06, 0.001, 0.00044368661915825537},
    {0.50, 1.9999999999999999e-06, 0.001, 0.00011856134389570395},
    {0.75, 1.3333333333333332e-06, 0.001, 2.644904775455583e-05},
    {1.00, 9.9999999999999995e-07, 0.001, 9.1230481918935475e-06},
    {0.35, 2.8571428571428571e-05, 0.01, 0.00045099152957020196},
    {0.50, 2.0000000000000002e-05, 0.01, 0.00012057336555472768},
    {0.75, 1.3333333333333335e-05, 0.01, 2.6913123465104312e-05},
    {1.00, 1.0000000000000001e-05, 0.01, 9.2868498696052551e-06},
    {0.35, 0.00028571428571428568, 0.1, 0.00046322529098843663},
    {0.50, 0.00020000000000000001, 0.1, 0.00012504860665312438},
    {0.75, 0.00013333333333333334, 0.1, 2.8220856470824184e-05},
    {1.00, 0.0001, 0.1, 9.814427941785413e-06},
    {0.35, 0.0028571428571428571, 1, 0.000451227072617557},
    {0.50, 0.002, 1, 0.00013000077572663293},
    {0.75, 0.0013333333333333333, 1, 3.1591320925725572e-05},
    {1.00, 0.001, 1, 1.1578693153978713e-05},
    {0.35, 0.028571428571428571, 10, 0.00048250350082012762},
    {0.50, 0.02, 10, 0.00015820439407356307},
    {0.75, 0.013333333333333334, 10, 4.4533915131916449e-05},
    {1.00, 0.01, 10, 1.811695822654269e-05},
    {0.35, 0.2857142857142857, 100, 0.0012886086107233461},
    {0.50, 0.20000000000000001, 100, 0.0004225120524741253},
    {0.75, 0.13333333333333333, 100, 0.00011893548214814602},
    {1.00, 0.10000000000000001, 100, 4.8384453856099793e-05},
    {0.35, 2.8571428571428568, 1000, 0.0093535175258857989},
    {0.50, 2, 1000, 0.0026947951661765997},
    {0.75, 1.3333333333333333, 1000, 0.00065485869948034563},
    {1.00, 1, 1000, 0.00024001553965798071},
    {0.35, 28.571428571428569, 10000, 0.085201363606210237},
    {0.50, 20, 10000, 0.023000280880969361},
    {0.75, 13.333333333333334, 10000, 0.0051906825905785525},
    {1.00, 10, 10000, 0.0018051748467159631},
};

TEST(DiFelice, MatchesHandValuesForRe1em3To1e4AndN035To1) {
  auto law = DragRegistry::instance().create("difelice", "test", fixCoupleSoilSettings().defaults());
  for (const auto& h : kHand) {
    const DragInput in{1e-3, 1000.0, 1e-3, h.n, h.slip};
    EXPECT_NEAR(particleReynolds(in), h.Re, 1e-12 * h.Re);
    // Round-off only: the closed form and the rewritten one agree to ~1e-15.
    EXPECT_NEAR(law->beta(in), h.beta, 1e-12 * h.beta) << "Re=" << h.Re << " n=" << h.n;
  }
}

TEST(DiFelice, ChiAndCdAtKnownPoints) {
  // The fix's defaults are the published constants
  const DiFeliceCoefficients c = diFeliceCoefficients(fixCoupleSoilSettings().defaults());
  EXPECT_DOUBLE_EQ(diFeliceChi(std::pow(10.0, 1.5), c), 3.7 - 0.65);  // the dip of chi
  EXPECT_DOUBLE_EQ(diFeliceChi(0.0, c), 3.7);
  EXPECT_NEAR(dallavalleCd(1.0, c), 5.43 * 5.43, 1e-12);
}

// Each law reads its own coefficients from the fix's keywords.
TEST(DragLaws, CoefficientsComeFromTheFixKeywords) {
  const SettingTable& fix = fixCoupleSoilSettings();
  const DragInput in{1e-3, 1000.0, 1e-3, 0.5, 1e-3};
  auto stokes = DragRegistry::instance().create("stokes", "t", fix.parse({{"drag", "stokes"}}, "t"));
  auto steeper = DragRegistry::instance().create(
      "stokes", "t", fix.parse({{"drag", "stokes"}, {"stokes_chi", "4.7"}, {"stokes_max_re", "0.5"}}, "t"));
  EXPECT_NEAR(steeper->beta(in) / stokes->beta(in), 1.0 / 0.5, 1e-12);  // one more power of n
  EXPECT_EQ(stokes->maxReynolds(), 1.0);
  EXPECT_EQ(steeper->maxReynolds(), 0.5);

  // Dallavalle's b = 0: beta ~ a^2 |u| (Newton), and chi without its dip is chi0.
  auto newton = DragRegistry::instance().create(
      "difelice", "t", fix.parse({{"difelice_cd_a", "1"}, {"difelice_cd_b", "1e-300"}, {"difelice_chi_dip", "0"}}, "t"));
  const double expected = 0.125 * kPi * 1000.0 * 1e-6 * 1e-3 * std::pow(0.5, 1.0 - 3.7);
  EXPECT_NEAR(newton->beta(in), expected, 1e-9 * expected);
}

TEST(DragLaws, ACoefficientOfALawNotChosenIsAnError) {
  try {
    fixCoupleSoilSettings().parse({{"drag", "difelice"}, {"stokes_chi", "3"}}, "fix cfd all couple/soil");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "fix cfd all couple/soil: stokes_chi is a coefficient of drag stokes, and drag is difelice: remove "
                 "stokes_chi or choose drag stokes");
  }
}

TEST(DiFelice, ZeroSlipLimitIsStokesTimes0p96) {
  // C_d -> 23.04/Re as Re -> 0, so beta -> (23.04/24) 3 pi mu d n^(-3.7): finite, not 0/0.
  auto law = DragRegistry::instance().create("difelice", "test", fixCoupleSoilSettings().defaults());
  for (double n : {0.4, 0.7, 1.0}) {
    const DragInput in{2e-4, 1000.0, 1e-3, n, 0.0};
    const double expected = 0.96 * 3.0 * M_PI * 1e-3 * 2e-4 * std::pow(n, -3.7);
    EXPECT_NEAR(law->beta(in), expected, 1e-12 * expected);
  }
}

TEST(DiFelice, SlopeIsTheLogDerivativeOfBeta) {
  // The fix's slip window rests on d ln beta / d ln slip: the exact form against a central
  // difference (error O(h^2) = 1e-8) from the Stokes to the Newton regime, including the
  // dip of chi at Re = 31.6 where the voidage term dominates.
  auto law = DragRegistry::instance().create("difelice", "test", fixCoupleSoilSettings().defaults());
  const double h = 1e-4;
  for (double n : {0.4, 0.7, 1.0})
    for (double Re : {1e-4, 1e-2, 1.0, 31.6, 1e2, 1e4}) {
      const double d = 5e-4, mu = 1e-3, rho = 1000.0;
      const DragInput in{d, rho, mu, n, Re * mu / (n * rho * d)};
      DragInput up = in, down = in;
      up.slip *= std::exp(h);
      down.slip *= std::exp(-h);
      const double numeric = (std::log(law->beta(up)) - std::log(law->beta(down))) / (2 * h);
      EXPECT_NEAR(law->slope(in), numeric, 1e-6) << "n " << n << " Re " << Re;
    }
  // Stokes-like at zero slip: beta does not change to first order.
  EXPECT_EQ(law->slope({5e-4, 1000.0, 1e-3, 0.5, 0.0}), 0.0);
  // The general one-sided difference every law inherits is within 1 % of the exact one.
  const DragInput mid{5e-4, 1000.0, 1e-3, 0.5, 0.05};
  EXPECT_NEAR(law->DragLaw::slope(mid), law->slope(mid), 0.01 * std::fabs(law->slope(mid)));
}

// The slip window is sized with a bound on the slope up to its far end (grain_drag.cpp).
// Di Felice's closed form, where it is taken, must never be below the slope anywhere on the
// way (sampled at 200 points, from the Stokes to the Newton regime and across the dip of
// chi), nor, for windows of up to 20 % of the slip, above it by more than 0.05; where it
// would be loose it hands over to the slopes at both ends (DragLaw's). It must be the one
// taken for the narrow windows of a flowing grain (Re >= 1, the window within 5 % of the
// slip), which is where the fix evaluates the law most often, but where the slope itself
// passes through zero.
TEST(DiFelice, SlopeBoundHoldsOverTheWindow) {
  auto law = DragRegistry::instance().create("difelice", "test", fixCoupleSoilSettings().defaults());
  const double d = 5e-4, mu = 1e-3, rho = 1000.0;
  int narrow = 0, narrowClosed = 0, closedForm = 0;
  for (double n : {0.35, 0.5, 0.7, 0.9, 1.0})
    for (double Re = 1e-3; Re < 2e4; Re *= 1.7)
      for (double f : {1.001, 1.05, 1.2, 2.0, 10.0}) {
        const DragInput in{d, rho, mu, n, Re * mu / (n * rho * d)};
        const double here = law->slope(in);
        const double bound = law->slopeBound(in, here, f * in.slip);
        const double ends = law->DragLaw::slopeBound(in, here, f * in.slip);
        double most = 0.0;
        for (int k = 0; k <= 200; ++k) {
          DragInput at = in;
          at.slip *= std::pow(f, k / 200.0);
          most = std::fmax(most, std::fabs(law->slope(at)));
        }
        const std::string where =
            "n " + std::to_string(n) + " Re " + std::to_string(Re) + " f " + std::to_string(f);
        EXPECT_GE(bound, ends * (1.0 - 1e-12)) << where;
        if (bound != ends) {
          ++closedForm;
          EXPECT_GE(bound, most * (1.0 - 1e-12)) << where;
          if (f <= 1.2) EXPECT_LE(bound, most + 0.05) << where;
        }
        if (Re >= 1.0 && f <= 1.05 && n < 1.0) {
          ++narrow;
          if (bound != ends) ++narrowClosed;
        }
      }
  EXPECT_GT(closedForm, 0);
  // All but where the slope itself passes through zero (T and D cancel)
  EXPECT_GE(narrowClosed, 0.95 * narrow)
      << narrowClosed << " of " << narrow << " narrow windows took the closed form";
}

TEST(DragRegistry, UnknownNameListsAllowedOnes) {
  try {
    DragRegistry::instance().create("ergun", "fix couple/soil: drag", fixCoupleSoilSettings().defaults());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("fix couple/soil: drag"), std::string::npos);
    EXPECT_NE(msg.find("'ergun'"), std::string::npos);
    EXPECT_NE(msg.find("difelice"), std::string::npos);
    EXPECT_NE(msg.find("stokes"), std::string::npos);
  }
}

TEST(Formulation, AMultipliesByPorosityAndBadNamesAreRejected) {
  EXPECT_DOUBLE_EQ(dragFactor(Formulation::A, 0.4), 0.4);
  EXPECT_DOUBLE_EQ(dragFactor(Formulation::B, 0.4), 1.0);
  EXPECT_EQ(FormulationRegistry::instance().create("A", "x"), Formulation::A);
  EXPECT_EQ(FormulationRegistry::instance().create("B", "x"), Formulation::B);
  try {
    FormulationRegistry::instance().create("C", "fix couple/soil: model");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "fix couple/soil: model: unknown value 'C'; allowed: A (fluid -n grad p, particle drag n^(2-chi) and "
                 "-V grad p), B (fluid -grad p, particle drag n^(1-chi) and Archimedes buoyancy)");
  }
}

}  // namespace
}  // namespace soilcfd

namespace soilcfd {
namespace {

TEST(Buoyancy, IsMinusDisplacedFluidWeight) {
  // Seed eq. (6): |F_b| = (1/6) pi rho_f d^3 g, against gravity.
  const Vec3 g{0.0, 0.0, -9.81};
  const Vec3 fb = buoyancy(2e-3, 1000.0, g);
  const double expected = M_PI / 6.0 * 1000.0 * 8e-9 * 9.81;
  EXPECT_NEAR(fb.z, expected, 1e-15);
  EXPECT_EQ(fb.x, 0.0);
  EXPECT_EQ(fb.y, 0.0);
}

}  // namespace
}  // namespace soilcfd
