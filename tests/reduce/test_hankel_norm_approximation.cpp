// Hankel-norm approximation (`--method hna`) and the absolute stability boundary, checked
// against SLICOT's published examples, Octave's hnamodred (SLICOT AB09JD), and the method's own
// invariants (which need no reference program).
//
// Reference figures: Octave 7.3 with the control package 3.4, `pkg load control`, printed with
// %.10g (SLICOT's 7-state example) or %.12g (the random models):
//   G = ss(A, B, C, D); [Gr, info] = hnamodred(G, 5);                  % AB09CD's example
//   [Gr, info] = hnamodred(G, 5, 'alpha', -0.6);                        % AB09ED's example
//   info.hsv, Gr.d, eig(Gr.a), norm(G - Gr, inf, 1e-10), freqresp(Gr, w)(:),
//   norm(G - btamodred(G, 5), inf, 1e-10) (and with 'alpha', -0.6)
// (norm's default tolerance, 0.01, gives the random model's H∞ error 6e-4 too low: 0.375766
// for 0.375987; at 1e-10 it agrees with rtmor's level set to all the digits printed.)
//   [Gr, info] = hnamodred(G, 3) for the random continuous and discrete models below.
// The example's data: SLICOT-Reference examples/AB09CD.dat and doc/AB09ED.html (the same
// 7-state model as AB09AD's, tests/reduce/reduction_fixtures.hpp), their results .res and
// html: HSVs 2.5139 2.0846 1.9178 0.7666 0.5473 0.0253 0.0246, Dr = [0.0126 -0.0126; 0.0005
// -0.0005; -0.0126 0.0126] (AB09CD) and, with ALPHA = -0.6, the HSVs of the alpha-stable part
// 1.9178 0.8621 0.7666 0.0336 0.0246, order 5, Dr = [0.0168 -0.0168; 0.0008 -0.0008; -0.0168
// 0.0168] (AB09ED).
#include <doctest/doctest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "analysis/approximation_error.hpp"
#include "analysis/frequency_response.hpp"
#include "analysis/hankel_singular_values.hpp"
#include "analysis/hinf_norm.hpp"
#include "analysis/poles.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/dense_balancing.hpp"
#include "reduce/hankel_norm_approximation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/errors.hpp"

using namespace rtmor;

namespace {

using Complex = std::complex<double>;

struct ResponsePoint {
  double omega;                  // rad/s
  std::vector<Complex> entries;  // G(jω) column by column (Octave's H(:)), 3 x 2
};

const std::vector<ResponsePoint> kAb09cdResponse = {
    {0,
     {{1.144865115, +0},
      {0.5152905443, +0},
      {1.157933259, +0},
      {1.157933259, +0},
      {-0.5152905443, +0},
      {1.144865115, +0}}},
    {0.5,
     {{1.22289126, -0.06631317611},
      {0.4621678504, -0.194388743},
      {1.054046221, -0.4991342151},
      {1.054046221, -0.4991342151},
      {-0.4621678504, +0.194388743},
      {1.22289126, -0.06631317611}}},
    {1,
     {{1.365852328, -0.2868877784},
      {0.3477032827, -0.3243207323},
      {0.7727011366, -0.9374495475},
      {0.7727011366, -0.9374495475},
      {-0.3477032827, +0.3243207323},
      {1.365852328, -0.2868877784}}},
    {2,
     {{1.253976895, -1.040100855},
      {0.1038049936, -0.4827216458},
      {-0.5281102057, -1.427484498},
      {-0.5281102057, -1.427484498},
      {-0.1038049936, +0.4827216458},
      {1.253976895, -1.040100855}}},
    {5,
     {{-0.7310563813, -0.2374842574},
      {-0.03147144412, +0.09130709048},
      {0.09892808526, +0.04124966853},
      {0.09892808526, +0.04124966853},
      {0.03147144412, -0.09130709048},
      {-0.7310563813, -0.2374842574}}},
    {20,
     {{-0.02921277454, +0.04083570273},
      {0.001516047146, +0.0008864634542},
      {-0.01260065394, -0.000708111804},
      {-0.01260065394, -0.000708111804},
      {-0.001516047146, -0.0008864634542},
      {-0.02921277454, +0.04083570273}}},
};
const std::vector<ResponsePoint> kAb09edResponse = {
    {0,
     {{1.142933652, +0},
      {0.5191120754, +0},
      {1.162967781, +0},
      {1.162967781, +0},
      {-0.5191120754, +0},
      {1.142933652, +0}}},
    {0.5,
     {{1.223127542, -0.06030926027},
      {0.4665805399, -0.1960281858},
      {1.059272843, -0.5002072822},
      {1.059272843, -0.5002072822},
      {-0.4665805399, +0.1960281858},
      {1.223127542, -0.06030926027}}},
    {1,
     {{1.373643431, -0.2774615199},
      {0.3516465653, -0.3294152649},
      {0.7766292041, -0.9408388622},
      {0.7766292041, -0.9408388622},
      {-0.3516465653, +0.3294152649},
      {1.373643431, -0.2774615199}}},
    {2,
     {{1.274815335, -1.04780633},
      {0.09839276746, -0.4925549779},
      {-0.5395066019, -1.42686407},
      {-0.5395066019, -1.42686407},
      {-0.09839276746, +0.4925549779},
      {1.274815335, -1.04780633}}},
    {5,
     {{-0.7408805507, -0.2353443986},
      {-0.02969245766, +0.09619189184},
      {0.1224966026, +0.03191112487},
      {0.1224966026, +0.03191112487},
      {0.02969245766, -0.09619189184},
      {-0.7408805507, -0.2353443986}}},
    {20,
     {{-0.02566388295, +0.04288805762},
      {0.002027104415, +0.0009026445161},
      {-0.01516092751, -0.006880832547},
      {-0.01516092751, -0.006880832547},
      {-0.002027104415, -0.0009026445161},
      {-0.02566388295, +0.04288805762}}},
};
const std::vector<ResponsePoint> kRandomResponse = {
    {0,
     {{0.982153974153, +0},
      {0.376784085245, +0},
      {-1.6351969044, +0},
      {1.12129879103, +0},
      {-0.732376407335, +0},
      {-0.670334506362, +0}}},
    {0.3,
     {{1.03096223328, -0.290212811242},
      {0.446886849485, +0.165619800923},
      {-1.51783372312, +0.962222318962},
      {1.19780148093, -0.103392672976},
      {-0.702952435907, +0.213702783299},
      {-0.71457586499, +0.52014379944}}},
    {1,
     {{-0.443143965147, -1.45894865046},
      {1.15756869994, -0.53414627383},
      {2.49295656641, +1.10325094549},
      {0.72694210432, -1.38714063724},
      {0.0934281298203, +0.226926913567},
      {1.91063020296, +1.99852904791}}},
    {3,
     {{-0.180020695851, +0.16157215202},
      {0.0766147589856, -0.416978338657},
      {-0.221804180031, -0.40377953619},
      {0.0451638355197, -0.417407316342},
      {-0.396985361002, +0.0876350713092},
      {0.962627982604, -0.518487774019}}},
    {10,
     {{0.138293731658, +0.160953988227},
      {-0.151008390479, -0.221056459851},
      {-0.144404494481, +0.0535219989328},
      {-0.202554580091, -0.272661745282},
      {-0.156176208449, +0.177702165193},
      {0.269590809515, -0.422794718731}}},
};
const std::vector<ResponsePoint> kRandomDiscreteResponse = {
    {0,
     {{1.00398373039, +0},
      {0.366140661033, +0},
      {-1.64275779017, +0},
      {1.12276343632, +0},
      {-0.781143339425, +0},
      {-0.689688239627, +0}}},
    {0.3,
     {{1.04665603594, -0.308048706012},
      {0.438667457491, +0.149447767384},
      {-1.50332122819, +0.993438773501},
      {1.19702188643, -0.124546277082},
      {-0.747190670665, +0.224771387144},
      {-0.720604311778, +0.546160540084}}},
    {1,
     {{-0.485704253339, -1.44059225613},
      {1.11227018113, -0.610605807853},
      {2.53605381122, +0.982476446236},
      {0.661615203859, -1.42478317528},
      {0.0568090142711, +0.224019089913},
      {2.00316878599, +1.9124162456}}},
    {3,
     {{-0.142738243814, +0.204678960848},
      {-0.0319295342331, -0.482810773578},
      {-0.286993642367, -0.374799718797},
      {-0.014567788314, -0.411804928076},
      {-0.422161002188, +0.127036338215},
      {0.856653256984, -0.62987959561}}},
    {10,
     {{0.203076025846, +0.158157904523},
      {-0.321450126305, -0.238161611882},
      {-0.12044583199, +0.0798190631261},
      {-0.249151386061, -0.229966080544},
      {-0.131874223178, +0.180327617055},
      {0.0894394892646, -0.420138227059}}},
};

// random_continuous and random_discrete: Octave 7.3 (control 3.4), randn("state", 21);
// rand("state", 21); n = 8; m = 2; p = 3; M = randn(n); A = M - (max(real(eig(M))) + 0.3)*eye(n);
// B = randn(n, m); C = randn(p, n); D = 0.1*randn(p, m); printed with %.17g; the discrete one is
// c2d(ss(A, B, C, D), 0.1, 'zoh').

StateSpace random_continuous() {
  Matrix A(8, 8), B(8, 2), C(3, 8), D(3, 2);
  A << -2.6984379589207688, 0.59124462571576286, 1.123663059334858, 0.73267671366952458,
      1.2882543546754333, -0.23862849121779592, -0.50912840567364526, -0.31882047575125805,  //
      0.081239834611335757, -2.2763356010892029, 0.35504162875926559, -0.26155238090849781,
      1.6729301410772408, -1.8987117747882265, 0.62036931367946946, 1.7730860776579624,  //
      -0.012376507567079201, -0.32826421616787971, -1.9689576177063322, -0.89769543163109389,
      -0.091934407431595477, -0.27176863372446819, -1.5135897371792915, 2.2941954014040018,  //
      -0.22631930065067143, 0.17441207261363881, -0.59064726967504777, -1.5324218834221586,
      -0.20659519480438632, 1.4154901665864645, -1.0483337806433743, -0.65098507291880459,  //
      0.87603101928254168, -0.7308200838247737, -0.85247371989702203, 0.0099866121929124731,
      -1.041337685260231, -1.2119072796474353, -0.49023095335129002, -0.25621124004854212,  //
      0.062743410364216309, 1.2905730410385525, -0.71893527693430448, 0.024070327305350511,
      0.94658866241158235, -1.6012504896856272, -1.196909320194274, 0.90239138435948663,  //
      -0.18242675779547393, -0.30729580569985782, 0.88190175222397749, 2.0200430137454792,
      0.25722476463946858, -1.2788150938502427, -2.7984944867987198, -0.85824395464296954,  //
      -1.5629141147921244, -2.0283144868742631, -0.14456352008379034, 1.8634643027721127,
      -1.7669959811223828, 0.99694771033631768, -0.12301094773728204, -2.452979492864356;
  B << 0.6092890694585843, 0.77114887411504396,   //
      -1.5152524029199139, 1.3798113545748216,    //
      1.1593307780036826, 0.31648608119009147,    //
      1.1788737460097893, 0.29081557322639601,    //
      0.7694150501943211, 0.0055945814796993917,  //
      0.23963028295127539, -0.49678583307152341,  //
      -0.10538636240084369, 0.73603338957190534,  //
      -0.024048664239854894, -0.08901121374026752;
  C << 0.70229552343682644, 0.00084470223067684787, -0.45238911432432899, 0.7789607032246747,
      -1.0857721018608597, 0.91685731161897299, 0.40244906675200526, -1.4190998665720058,  //
      0.40692162874667287, -0.92789007650495359, 0.24812565473124643, 1.3966767120604779,
      0.22540621811334857, -2.3496003070056863, -1.4552307097907811, -0.39066104113614336,  //
      -1.0705190808700633, 1.1821730800560628, 2.1537362685700043, 0.5740159783445371,
      -0.19547569822901734, -0.53053253798207267, 1.1256643601127378, -1.5631823298755896;
  D << 0.11570716768317311, -0.077621511991248643,  //
      -0.21791363615939272, -0.072444824393551585,  //
      -0.095012899300210091, 0.18100321693698976;
  StateSpace g = test::make_model(A, B, C);
  g.D = D;
  return g;
}

StateSpace random_discrete() {
  Matrix A(8, 8), B(8, 2), C(3, 8), D(3, 2);
  A << 0.76935120774323462, 0.04227824405804425, 0.082790967130092319, 0.04866399738884928,
      0.10994981929720235, -0.025596627892475934, -0.047536131596125103, -0.013292417941715224,  //
      0.00042999650194481962, 0.76672861186838681, 0.030394680695449382, -0.0046346634104296016,
      0.12072212200192442, -0.15989749182702856, 0.051202199740268343, 0.13107001376587263,  //
      -0.014624743390614751, -0.044374217654341214, 0.81689105153611641, -0.069531128432797185,
      -0.030407767024463447, -0.0053818734393593732, -0.11630697639013543, 0.18744849435702218,  //
      -0.013647687150876952, 0.029190986373187486, -0.057080707595318088, 0.84615197286274113,
      -0.0074579765974207802, 0.12276132447358511, -0.085443813380676262, -0.047739367003328245,  //
      0.074981173569700771, -0.06110969258091202, -0.068000254042149544, 0.00070367760989498596,
      0.89873103588674319, -0.099484263570900872, -0.033138857633301239, -0.038682915813391512,  //
      0.003941908670088267, 0.098078349318058838, -0.066223527428649273, 0.0015320220795495181,
      0.083858256049935354, 0.84818111392255491, -0.090818103475939951, 0.077963345558325486,  //
      -0.0098380741828161481, -0.023770682748545123, 0.066774956032010224, 0.15228332908039094,
      0.017915038634816003, -0.094259102214662244, 0.74806080515434625, -0.069583601362830594,  //
      -0.12882483088179109, -0.14863700956712406, -0.023719078410164969, 0.14854325093388934,
      -0.16625657585214115, 0.1193847245354097, -0.019532520474902875, 0.77137979125507494;
  B << 0.063001437448916064, 0.072252134563835543,    //
      -0.12991502594640761, 0.1280274263770515,       //
      0.10274979268643801, 0.01904899859517933,       //
      0.10464083188128298, 0.02072533886242299,       //
      0.075099204689127494, -0.00067583376009243954,  //
      0.014020823500389664, -0.043288011973630025,    //
      0.006197318813167256, 0.068261636106976498,     //
      0.00942042616495933, -0.026126357053355264;
  C << 0.70229552343682644, 0.00084470223067684787, -0.45238911432432899, 0.7789607032246747,
      -1.0857721018608597, 0.91685731161897299, 0.40244906675200526, -1.4190998665720058,  //
      0.40692162874667287, -0.92789007650495359, 0.24812565473124643, 1.3966767120604779,
      0.22540621811334857, -2.3496003070056863, -1.4552307097907811, -0.39066104113614336,  //
      -1.0705190808700633, 1.1821730800560628, 2.1537362685700043, 0.5740159783445371,
      -0.19547569822901734, -0.53053253798207267, 1.1256643601127378, -1.5631823298755896;
  D << 0.11570716768317311, -0.077621511991248643,  //
      -0.21791363615939272, -0.072444824393551585,  //
      -0.095012899300210091, 0.18100321693698976;
  StateSpace g = test::make_model(A, B, C, 0.1);
  g.D = D;
  return g;
}

ReductionOptions hna_order(Index order) {
  ReductionOptions o;
  o.method = TruncationMethod::kHankelNorm;
  o.order = order;
  return o;
}

// Octave printed 10 (12) significant digits; the two computations (SLICOT's and rtmor's) agree
// far below that, so the tolerance is the printing's.
void check_response(const StateSpace& g, const std::vector<ResponsePoint>& reference,
                    double printed) {
  const FrequencyResponse response(g);
  for (const ResponsePoint& point : reference) {
    const Eigen::MatrixXcd H = response.at_frequency(point.omega);
    REQUIRE(H.size() == static_cast<Index>(point.entries.size()));
    for (Index i = 0; i < H.size(); ++i) {
      INFO("omega = " << point.omega << ", entry " << i);
      CHECK(std::abs(H(i) - point.entries[static_cast<std::size_t>(i)]) <=
            printed * std::max(1.0, std::abs(point.entries[static_cast<std::size_t>(i)])));
    }
  }
}

void check_values(const Vector& computed, const std::vector<double>& reference, double printed) {
  REQUIRE(computed.size() == static_cast<Index>(reference.size()));
  for (Index i = 0; i < computed.size(); ++i)
    CHECK(computed(i) == doctest::Approx(reference[static_cast<std::size_t>(i)]).epsilon(printed));
}

// D column by column against Octave's Gr.d' printed row by row.
void check_feedthrough(const Matrix& D, const std::vector<double>& rows, double printed) {
  REQUIRE(D.size() == static_cast<Index>(rows.size()));
  for (Index i = 0; i < D.rows(); ++i) {
    for (Index j = 0; j < D.cols(); ++j)
      CHECK(std::abs(D(i, j) - rows[static_cast<std::size_t>(i * D.cols() + j)]) <= printed);
  }
}

// The poles sorted by real part, then imaginary part.
std::vector<Complex> sorted_poles(const Matrix& A) {
  const Eigen::VectorXcd p = poles(A);
  std::vector<Complex> out(p.data(), p.data() + p.size());
  std::sort(out.begin(), out.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

void check_poles(const Matrix& A, std::vector<Complex> reference, double printed) {
  std::sort(reference.begin(), reference.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  const std::vector<Complex> computed = sorted_poles(A);
  REQUIRE(computed.size() == reference.size());
  for (std::size_t i = 0; i < computed.size(); ++i)
    CHECK(std::abs(computed[i] - reference[i]) <= printed * std::max(1.0, std::abs(reference[i])));
}

}  // namespace

TEST_CASE(
    "hna on SLICOT's AB09CD example: the HSVs, D, poles, response and H-inf error of "
    "Octave's hnamodred") {
  const StateSpace g = test::slicot_ab09ad_example();
  const ReductionResult r = reduce_balanced(g, hna_order(5));
  check_values(r.hsv,
               {2.513879367, 2.084562524, 1.917795348, 0.7666414981, 0.5472854224, 0.02526614104,
                0.0245823948},
               1e-9);
  CHECK(r.order == 5);
  CHECK(r.kept_unstable == 0);
  // SLICOT's printed Dr (4 decimals) and Octave's.
  check_feedthrough(r.reduced.D, {0.0126, -0.0126, 0.0005, -0.0005, -0.0126, 0.0126}, 5e-5);
  check_feedthrough(r.reduced.D,
                    {0.01262843756, -0.01262843756, 0.0004838090637, -0.0004838090637,
                     -0.01262843756, 0.01262843756},
                    1e-11);
  check_poles(r.reduced.A,
              {{-0.5038073649, 3.121083861},
               {-0.5038073649, -3.121083861},
               {-1.517145462, 0.0},
               {-1.29248383, 2.139671999},
               {-1.29248383, -2.139671999}},
              1e-9);
  check_response(r.reduced, kAb09cdResponse, 1e-9);
  // The figures: HNA's worst-case error 0.0487 against balanced truncation's 0.0505.
  REQUIRE(r.hinf_error);
  CHECK(*r.hinf_error == doctest::Approx(0.04867411549).epsilon(1e-8));
  ReductionOptions bt = hna_order(5);
  bt.method = TruncationMethod::kBalancingFree;
  CHECK(*reduce_balanced(g, bt).hinf_error == doctest::Approx(0.05053228208).epsilon(1e-8));
  // The Hankel error and the bound: sigma_6 <= error <= sigma_6 + 2 sigma_7.
  REQUIRE(r.hankel_error);
  CHECK(*r.hankel_error == doctest::Approx(0.02526614104).epsilon(1e-9));
  CHECK(r.error_bound == doctest::Approx(0.02526614104 + 2 * 0.0245823948).epsilon(1e-9));
  CHECK(*r.hankel_error <= *r.hinf_error);
  CHECK(*r.hinf_error <= r.error_bound);
}

TEST_CASE(
    "hna with the stability boundary -0.6 on AB09ED's example: two poles kept exactly, the "
    "rest as Octave's hnamodred") {
  const StateSpace g = test::slicot_ab09ad_example();
  ReductionOptions o = hna_order(5);
  o.stability_boundary = -0.6;
  const ReductionResult r = reduce_balanced(g, o);
  check_values(r.hsv, {1.917795348, 0.8621339217, 0.7666414981, 0.03364385808, 0.0245823948}, 1e-9);
  CHECK(r.order == 5);
  CHECK(r.kept_unstable == 2);
  check_feedthrough(r.reduced.D, {0.0168, -0.0168, 0.0008, -0.0008, -0.0168, 0.0168}, 5e-5);
  check_feedthrough(r.reduced.D,
                    {0.01681332108, -0.01681332108, 0.000760961326, -0.000760961326, -0.01681332108,
                     0.01681332108},
                    1e-11);
  check_poles(r.reduced.A,
              {{-0.5181265658, 3.125924262},
               {-0.5181265658, -3.125924262},
               {-1.276888415, 2.131776559},
               {-1.276888415, -2.131776559},
               {-1.549579655, 0.0}},
              1e-9);
  check_response(r.reduced, kAb09edResponse, 1e-9);
  // 0.0455 against balanced truncation's 0.0673 (the figures).
  REQUIRE(r.hinf_error);
  CHECK(*r.hinf_error == doctest::Approx(0.04557105655).epsilon(1e-8));
  ReductionOptions bt = o;
  bt.method = TruncationMethod::kBalancingFree;
  CHECK(*reduce_balanced(g, bt).hinf_error == doctest::Approx(0.06728771617).epsilon(1e-8));
  CHECK(r.error_bound == doctest::Approx(0.03364385808 + 2 * 0.0245823948).epsilon(1e-9));
}

TEST_CASE(
    "hna on a random continuous and a random discrete model agrees with Octave's "
    "hnamodred") {
  SUBCASE("continuous") {
    const ReductionResult r = reduce_balanced(random_continuous(), hna_order(3));
    check_values(r.hsv,
                 {3.16953701775, 2.23799509798, 0.721825391475, 0.300055979839, 0.213701836797,
                  0.0715948312285, 0.0264016176152, 0.00593017614801},
                 1e-11);
    CHECK(r.order == 3);
    check_feedthrough(r.reduced.D,
                      {0.229019397534, -0.316132303694, -0.230631160342, -0.0456757213121,
                       -0.0352003210277, 0.0551037847546},
                      1e-11);
    check_response(r.reduced, kRandomResponse, 1e-11);
    REQUIRE(r.hinf_error);
    CHECK(*r.hinf_error == doctest::Approx(0.375987310262).epsilon(1e-8));
    CHECK(*r.hinf_error >= r.hsv(3));
    CHECK(*r.hinf_error <= r.error_bound);
  }
  SUBCASE("discrete (through the bilinear map)") {
    const ReductionResult r = reduce_balanced(random_discrete(), hna_order(3));
    check_values(r.hsv,
                 {3.18562294385, 2.29686723559, 0.805314120549, 0.31307866025, 0.249764569563,
                  0.0788178747238, 0.0281522245791, 0.0067673106072},
                 1e-11);
    CHECK(r.reduced.sample_time == 0.1);
    check_feedthrough(r.reduced.D,
                      {0.194041595693, -0.203355484868, -0.269942099273, -0.135554463876,
                       -0.0643284391715, 0.134653454031},
                      1e-11);
    check_response(r.reduced, kRandomDiscreteResponse, 1e-11);
    REQUIRE(r.hinf_error);
    CHECK(*r.hinf_error == doctest::Approx(0.43289406088).epsilon(1e-8));
  }
}

// The checks below need no reference program: what the theory says of every optimal
// Hankel-norm approximation (Glover 1984, Theorem 6.3).

// Gs's minimal balanced realization (sr at the minimal order) and its σ.
struct Balanced {
  StateSpace model;
  Vector sigma;
};

Balanced balanced_minimal(const StateSpace& g) {
  const auto path = dense_balancing(g, kDefaultStabilityMargin, BalancingUse::kReduction);
  const Index minimal = *path->hsv().minimal_order;
  return {path->reduce_stable_part(minimal, TruncationMethod::kSquareRoot),
          path->hsv().sigma.head(minimal)};
}

TEST_CASE("hna's Hankel-norm error is sigma_(k+1), and G minus its all-pass dilation is all-pass") {
  SUBCASE("SISO: |E(jw)| = sigma_(k+1) at every frequency") {
    const StateSpace g = test::random_structure(6, 1, 1, 7);
    const Balanced b = balanced_minimal(g);
    for (const Index k : {Index(1), Index(4), Index(9)}) {
      CAPTURE(k);
      const HankelNormApproximant h = hankel_norm_approximation(b.model, b.sigma, k);
      CHECK(h.stable.states() == k);
      CHECK(h.multiplicity == 1);
      CHECK(h.sigma == b.sigma(k));
      // The dilation Gs + F: E = G − Gs − F is all-pass with gain σ_{k+1} on the whole axis.
      const FrequencyResponse G(g), S(h.stable), F(h.antistable);
      for (const double w : {0.0, 0.5, 3.0, 10.0, 42.0, 100.0, 1e3}) {
        const Complex e = (G.at_frequency(w) - S.at_frequency(w) - F.at_frequency(w))(0, 0);
        CHECK(std::abs(e) == doctest::Approx(h.sigma).epsilon(1e-7));
      }
      // ‖G − Gs‖_H = σ_{k+1}: the largest HSV of the (stable) error system.
      const HankelSingularValues e =
          hankel_singular_values(difference(g, h.stable), kDefaultStabilityMargin);
      CHECK(e.hsv(0) == doctest::Approx(h.sigma).epsilon(1e-7));
      CHECK(e.unstable_states == 0);
    }
  }
  SUBCASE("MIMO: sigma_max(E(jw)) <= sigma_(k+1), the Hankel error sigma_(k+1)") {
    const StateSpace g = test::random_structure(8, 2, 3, 11);
    const Balanced b = balanced_minimal(g);
    const Index k = 5;
    const HankelNormApproximant h = hankel_norm_approximation(b.model, b.sigma, k);
    const FrequencyResponse G(g), S(h.stable), F(h.antistable);
    double largest = 0.0;
    for (double w = 0.1; w < 1e3; w *= 1.07) {
      const Eigen::MatrixXcd E = G.at_frequency(w) - S.at_frequency(w) - F.at_frequency(w);
      largest = std::max(largest, largest_singular_value(E));
      CHECK(largest_singular_value(E) <= h.sigma * (1 + 1e-7));
    }
    CHECK(largest >= 0.5 * h.sigma);  // the sweep sees the error, not a zero
    const HankelSingularValues e =
        hankel_singular_values(difference(g, h.stable), kDefaultStabilityMargin);
    CHECK(e.hsv(0) == doctest::Approx(h.sigma).epsilon(1e-7));
    // The H∞ error lies between σ_{k+1} and the bound.
    const double hinf = hinf_norm(difference(g, h.stable)).value;
    CHECK(hinf >= h.sigma * (1 - 1e-9));
    CHECK(hinf <= hankel_norm_error_bound(b.sigma, k, b.sigma.size()));
  }
}

TEST_CASE("hna approximates the copies of a multiple Hankel singular value together") {
  // diag(g, g): every σ of g twice. Order 3 would split the pair σ_3 = σ_4.
  const StateSpace g1 = test::random_structure(3, 1, 1, 5);
  const Index n = g1.states();
  Matrix A = Matrix::Zero(2 * n, 2 * n), B = Matrix::Zero(2 * n, 2), C = Matrix::Zero(2, 2 * n);
  A.topLeftCorner(n, n) = g1.A;
  A.bottomRightCorner(n, n) = g1.A;
  B.block(0, 0, n, 1) = g1.B;
  B.block(n, 1, n, 1) = g1.B;
  C.block(0, 0, 1, n) = g1.C;
  C.block(1, n, 1, n) = g1.C;
  const StateSpace g = test::make_model(A, B, C);
  const ReductionResult r = reduce_balanced(g, hna_order(3));
  CHECK(r.order == 2);
  const auto lowered = std::find_if(r.notes.begin(), r.notes.end(), [](const ReductionNote& note) {
    return note.code == NoteCode::kHankelMultipleSigma;
  });
  REQUIRE(lowered != r.notes.end());
  CHECK(lowered->message.find("lowered from 3 to 2") != std::string::npos);
  CHECK(lowered->message.find("multiplicity 2") != std::string::npos);
  // Both copies go at once: the Hankel error is σ_3 (= σ_4), the bound counts it once.
  REQUIRE(r.hankel_error);
  CHECK(*r.hankel_error == doctest::Approx(r.hsv(2)).epsilon(1e-12));
  const HankelSingularValues e =
      hankel_singular_values(difference(g, r.reduced), kDefaultStabilityMargin);
  CHECK(e.hsv(0) == doctest::Approx(r.hsv(2)).epsilon(1e-7));
  CHECK(*r.hinf_error <= r.error_bound);
  CHECK(hankel_norm_order(r.hsv, 3, r.hsv.size()).multiplicity == 2);
  // σ_3 once, then each distinct σ after its copies once: σ_5, σ_7, σ_9, σ_11 (of 12, in pairs).
  REQUIRE(r.hsv.size() == 12);
  CHECK(
      hankel_norm_error_bound(r.hsv, 2, r.hsv.size()) ==
      doctest::Approx(r.hsv(2) + 2 * (r.hsv(4) + r.hsv(6) + r.hsv(8) + r.hsv(10))).epsilon(1e-12));
}

TEST_CASE("the stability boundary splits where it says, and the part it keeps is exact") {
  // Two slow poles right of alpha = -0.5 (-0.1, -0.3), three fast ones left of it.
  Matrix A = Matrix::Zero(5, 5);
  A.diagonal() << -0.1, -0.3, -1.0, -2.0, -5.0;
  A(2, 3) = 0.5;  // not diagonal: the split is a real decoupling
  Matrix B(5, 1), C(1, 5);
  B << 1.0, 0.5, 1.0, -1.0, 2.0;
  C << 0.3, 1.0, 1.0, 0.7, 0.4;
  const StateSpace g = test::make_model(A, B, C);
  // The slow part alone, as it should be kept: (diag(-0.1, -0.3), B₁, C₁).
  StateSpace slow = test::make_model(A.topLeftCorner(2, 2), B.topRows(2), C.leftCols(2));
  for (const auto method : {TruncationMethod::kHankelNorm, TruncationMethod::kBalancingFree}) {
    CAPTURE(to_string(method));
    ReductionOptions o;
    o.method = method;
    o.stability_boundary = -0.5;
    o.order = 2;  // the kept part only
    const ReductionResult r = reduce_balanced(g, o);
    CHECK(r.kept_unstable == 2);
    CHECK(r.hsv.size() == 3);
    // Kept exactly: Gr − D̂ is the slow part, pole for pole and residue for residue.
    StateSpace kept = r.reduced;
    kept.D.setZero();
    for (const double w : {0.0, 0.05, 0.2, 1.0, 10.0}) {
      const Complex d =
          (FrequencyResponse(kept).at_frequency(w) - FrequencyResponse(slow).at_frequency(w))(0, 0);
      CHECK(std::abs(d) <= 1e-12);
    }
    o.order = 3;
    const std::vector<Complex> p = sorted_poles(reduce_balanced(g, o).reduced.A);
    REQUIRE(p.size() == 3);
    CHECK(std::abs(p[1] - Complex(-0.3, 0.0)) <= 1e-13);
    CHECK(std::abs(p[2] - Complex(-0.1, 0.0)) <= 1e-13);
    CHECK(p[0].real() < -0.5);
  }
  // Without the boundary (the margin), every pole is stable and reduced.
  ReductionOptions o;
  o.order = 2;
  CHECK(reduce_balanced(g, o).kept_unstable == 0);
  SUBCASE("discrete: |z| < alpha") {
    Matrix Ad = Matrix::Zero(3, 3);
    Ad.diagonal() << 0.95, 0.5, 0.2;
    const StateSpace gd = test::make_model(Ad, Matrix::Ones(3, 1), Matrix::Ones(1, 3), 0.01);
    ReductionOptions od;
    od.method = TruncationMethod::kHankelNorm;
    od.stability_boundary = 0.9;
    od.order = 2;
    const ReductionResult r = reduce_balanced(gd, od);
    CHECK(r.kept_unstable == 1);
    const std::vector<Complex> p = sorted_poles(r.reduced.A);
    CHECK(std::abs(p.back() - Complex(0.95, 0.0)) <= 1e-13);
  }
}

TEST_CASE(
    "the stability boundary is checked: not with a margin, its sign by time domain, dense "
    "path only") {
  const StateSpace g = test::slicot_ab09ad_example();
  ReductionOptions o = hna_order(5);
  o.stability_boundary = -0.6;
  o.stability_margin_given = true;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, o),
                       doctest::Contains("both choose which poles are stable; give one of them"),
                       InputError);
  o.stability_margin_given = false;
  o.stability_boundary = 0.2;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, o), doctest::Contains("must be <= 0"), InputError);
  StateSpace d = g;
  d.sample_time = 0.1;
  d.A = 0.1 * Matrix::Identity(7, 7);
  o.stability_boundary = -0.2;
  CHECK_THROWS_WITH_AS(reduce_balanced(d, o), doctest::Contains("must be in [0, 1]"), InputError);
  o.stability_boundary = -0.6;
  o.path = ReductionPath::kSparse;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, o), doctest::Contains("needs the dense path"),
                       InputError);
  o.method = TruncationMethod::kBalancingFree;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, o),
                       doctest::Contains("stability boundary is applied on the dense path only"),
                       InputError);
}
