#pragma once
/// @file detail/sici_impl.hpp
/// Internals of cw/sici.hpp: coefficients and the double-precision kernels for Si, Ci, f, g.
///
/// Everything here works in double for x > 0 finite; the public templates in cw/sici.hpp handle
/// signs, 0, inf, NaN and the float instantiation (which rounds these double results).
///
/// Algorithm by range (x > 0):
///   Si:  x < 2      Taylor series Si(x) = x sum_k (-1)^k x^(2k) / ((2k+1)(2k+1)!)      (DLMF 6.6.5)
///        x >= 2     Si = pi/2 - f cos x - g sin x                                       (DLMF 6.2.20)
///   Ci:  x < 1/2    Ci = (gamma + ln x) + x^2 P(x^2), with gamma + ln x = ln(x e^gamma)
///                   evaluated with an exact product (fma) so it stays accurate near x = e^-gamma
///                   (DLMF 6.6.6)
///        [1/2, 1)   Ci = (x - x0) Q0(x), Chebyshev; x0 = 0.6165... the first zero of Ci
///        [1, 2)     Ci direct Chebyshev
///        [2, 4)     Ci = (x - x1) Q1(x), Chebyshev; x1 = 3.3842... the second zero of Ci
///        x >= 4     Ci = f sin x - g cos x                                              (DLMF 6.2.19)
///   f,g: x < 1/2    from Si and Ci by their definitions (DLMF 6.2.17-6.2.18), rearranged so that
///                   no cancellation occurs: f = pi/2 + [Ci sin x - Si cos x - (pi/2)(1 - cos x)],
///                   g = -Ci cos x + (pi/2 - Si) sin x
///        [1/2, 64)  a Chebyshev series per octave [2^k, 2^(k+1)], in u = x / 2^(k-1) - 3, which is
///                   exact in floating point; of f and g on [1/2, 2), of the flatter x f and x^2 g
///                   (both -> 1) from 2 on
///        x >= 64    asymptotic series x f ~ sum (-1)^k (2k)!/x^(2k), x^2 g ~ sum (-1)^k (2k+1)!/x^(2k)
///                   (DLMF 6.12.3-6.12.4); enveloping for x > 0, truncation error < 1e-18 at x = 64
/// All coefficients are generated with mpmath by tests/data/gen_sici.py --coeffs; the Chebyshev
/// series are truncated where the dropped tail is below 2e-19 relative.
/// Near the zeros of Ci beyond x1 the error of Ci is absolute, about one ulp of the envelope
/// sqrt(f^2 + g^2) ~ 1/x, which is what the sin/cos representation can deliver.

#include <cmath>
#include <cstddef>

namespace cw::detail {

// clang-format off
// BEGIN GENERATED (tests/data/gen_sici.py --coeffs)
/// Si(x)/x = sum_k kSiTaylor[k] x^(2k), |x| < 2 (DLMF 6.6.5).
inline constexpr double kSiTaylor[] = {
    1.0,
    -0.05555555555555555,
    0.0016666666666666668,
    -2.834467120181406e-05,
    3.0619243582206544e-07,
    -2.27746439867652e-09,
    1.2353110643708935e-11,
    -5.0981091545465446e-14,
    1.6537983849091297e-16,
    -4.326650129802279e-19,
    9.32044812542441e-22,
    -1.6818131176655147e-24,
};

/// (Ci(x) - gamma - ln x)/x^2 = sum_j kCinTaylor[j] x^(2j), |x| <= 1/2 (DLMF 6.6.6).
inline constexpr double kCinTaylor[] = {
    -0.25,
    0.010416666666666666,
    -0.0002314814814814815,
    3.1001984126984127e-06,
    -2.755731922398589e-08,
    1.7397297489890083e-10,
    -8.193389712664089e-13,
    2.9871733327421158e-15,
};

/// x f(x) ~ sum_k kFAsymptotic[k] x^(-2k), used for x >= 64 (DLMF 6.12.3).
inline constexpr double kFAsymptotic[] = {
    1.0,
    -2.0,
    24.0,
    -720.0,
    40320.0,
    -3628800.0,
    479001600.0,
    -87178291200.0,
    20922789888000.0,
    -6402373705728000.0,
    2.43290200817664e+18,
    -1.1240007277776077e+21,
};

/// x^2 g(x) ~ sum_k kGAsymptotic[k] x^(-2k), used for x >= 64 (DLMF 6.12.4).
inline constexpr double kGAsymptotic[] = {
    1.0,
    -6.0,
    120.0,
    -5040.0,
    362880.0,
    -39916800.0,
    6227020800.0,
    -1307674368000.0,
    355687428096000.0,
    -1.21645100408832e+17,
    5.109094217170944e+19,
    -2.585201673888498e+22,
    1.5511210043330986e+25,
    -1.0888869450418352e+28,
};

/// f on [0.5, 1]: Chebyshev series in u = 2x/0.5 - 3 (c_0 halved).
inline constexpr double kFChebHalf[] = {
    0.7309786739101765,
    -0.11862540321443422,
    0.009917697866478002,
    -0.0009030934473673222,
    9.063732663044176e-05,
    -9.92663110985679e-06,
    1.1667495781024292e-06,
    -1.4488710301706506e-07,
    1.8774898736595794e-08,
    -2.515462733505993e-09,
    3.461073604381669e-10,
    -4.8660995673683836e-11,
    6.964542080286144e-12,
    -1.0117957284848426e-12,
    1.4886924069322927e-13,
    -2.214391150071791e-14,
    3.3251958363226654e-15,
    -5.034826769564547e-16,
    7.679546029778597e-17,
    -1.1790135237799516e-17,
    1.8206970044766402e-18,
    -2.8264398609601338e-19,
};

/// g on [0.5, 1]: Chebyshev series in u = 2x/0.5 - 3 (c_0 halved).
inline constexpr double kGChebHalf[] = {
    0.48554141643894577,
    -0.16164079426338543,
    0.022079607162417733,
    -0.0029576283997374076,
    0.00040536442560199865,
    -5.723394756327135e-05,
    8.299181207727037e-06,
    -1.2299678143547478e-06,
    1.8550343877139303e-07,
    -2.837429521261695e-08,
    4.390121958961539e-09,
    -6.857063775635987e-10,
    1.0795433967736175e-10,
    -1.711033785612888e-11,
    2.727583914938115e-12,
    -4.3698289848720407e-13,
    7.031453485196569e-14,
    -1.135783143790293e-14,
    1.8408907858878595e-15,
    -2.9928515502174955e-16,
    4.8790229742333126e-17,
    -7.973634305487081e-18,
    1.3060400782028784e-18,
    -2.1436181292213717e-19,
};

/// f on [1, 2]: Chebyshev series in u = 2x/1 - 3 (c_0 halved).
inline constexpr double kFCheb1[] = {
    0.49826494947386385,
    -0.1099044900390239,
    0.011821824684245497,
    -0.0012922610595509875,
    0.0001463672308961282,
    -1.7289814805464155e-05,
    2.1284600490079145e-06,
    -2.719467165837139e-07,
    3.587749634036194e-08,
    -4.8633300674322545e-09,
    6.744461203594267e-10,
    -9.534662520160339e-11,
    1.3700526363660045e-11,
    -1.9962371057839424e-12,
    2.943689805712153e-13,
    -4.386237308529075e-14,
    6.595508945755539e-15,
    -9.997518629675892e-16,
    1.5262709217326408e-16,
    -2.3449598648046143e-17,
    3.623446464285549e-18,
    -5.62794032404807e-19,
    8.782334282364005e-20,
};

/// g on [1, 2]: Chebyshev series in u = 2x/1 - 3 (c_0 halved).
inline constexpr double kGCheb1[] = {
    0.22773934152826045,
    -0.09696873194174925,
    0.0158607229004253,
    -0.0023941344677852754,
    0.00035359018581344924,
    -5.2258773447223816e-05,
    7.79388970416618e-06,
    -1.1757322710338679e-06,
    1.7938163982218984e-07,
    -2.765238814228574e-08,
    4.301757394628677e-09,
    -6.745433279086708e-10,
    1.06505885758128e-10,
    -1.6918062452988645e-11,
    2.7015562573629975e-12,
    -4.333995410005873e-13,
    6.981387224555253e-14,
    -1.1286968472232786e-14,
    1.8307455637564677e-15,
    -2.978178357577716e-16,
    4.8576066504960755e-17,
    -7.942118614927717e-18,
    1.3013677829569683e-18,
    -2.1366444644739267e-19,
    3.5144847311764675e-20,
};

/// x f(x) on [2, 4]: Chebyshev series in u = 2x/2 - 3 (c_0 halved).
inline constexpr double kFCheb2[] = {
    0.8668085304666241,
    0.0580537510914653,
    -0.009230796384335297,
    0.00128856351896558,
    -0.00016885862238346408,
    2.1485606958711205e-05,
    -2.7065993381023186e-06,
    3.4153559284999277e-07,
    -4.34714034253198e-08,
    5.602836454513526e-09,
    -7.325781956566168e-10,
    9.722711089271672e-11,
    -1.3095202482066637e-11,
    1.7887043841677715e-12,
    -2.475590564527787e-13,
    3.468230302784729e-14,
    -4.913594440675975e-15,
    7.033066554292328e-16,
    -1.016165076189391e-16,
    1.4808471570589163e-17,
    -2.1750420503111865e-18,
    3.2177539978728473e-19,
};

/// x^2 g(x) on [2, 4]: Chebyshev series in u = 2x/2 - 3 (c_0 halved).
inline constexpr double kGCheb2[] = {
    0.6998742167252028,
    0.10697061095228265,
    -0.013238510087056706,
    0.0013553084161213977,
    -0.00011945624192888092,
    8.742158601687122e-06,
    -4.1009568465321626e-07,
    -2.070499235158327e-08,
    1.0159893707009332e-08,
    -2.090435121841475e-09,
    3.548781212783595e-10,
    -5.570989441767675e-11,
    8.426047021245563e-12,
    -1.2515028209586406e-12,
    1.8437583680704596e-13,
    -2.7094104533239882e-14,
    3.984269935686636e-15,
    -5.874086505453011e-16,
    8.691853456891093e-17,
    -1.2915555111215531e-17,
    1.927781037575902e-18,
    -2.890540826327183e-19,
};

/// x f(x) on [4, 8]: Chebyshev series in u = 2x/4 - 3 (c_0 halved).
inline constexpr double kFCheb4[] = {
    0.9505147022804984,
    0.02712417350688255,
    -0.005471855387492158,
    0.0009629629769678516,
    -0.00015681805621603853,
    2.4330543159208324e-05,
    -3.6587344413676573e-06,
    5.392325665948534e-07,
    -7.848999883746882e-08,
    1.134487828343888e-08,
    -1.6346300957923895e-09,
    2.354407821828851e-10,
    -3.396591153404287e-11,
    4.914728996811001e-12,
    -7.139222887088747e-13,
    1.0417244851323994e-13,
    -1.5274049642572915e-14,
    2.2507442724645746e-15,
    -3.3333770575665623e-16,
    4.9614182779986135e-17,
    -7.420627051302334e-18,
    1.1151200022254182e-18,
    -1.6833368385409282e-19,
};

/// x^2 g(x) on [4, 8]: Chebyshev series in u = 2x/4 - 3 (c_0 halved).
inline constexpr double kGCheb4[] = {
    0.8716924987487388,
    0.0635326384759239,
    -0.011314932184700283,
    0.0017222257338894214,
    -0.00023754426785130354,
    3.0501597595449696e-05,
    -3.6932828127430764e-06,
    4.2319087580615695e-07,
    -4.559721213473902e-08,
    4.515114011162577e-09,
    -3.847077450375071e-10,
    2.162391732488011e-11,
    1.1561669588479075e-12,
    -7.076853420018136e-13,
    1.7116750500124605e-13,
    -3.3650455603443574e-14,
    6.039274053728868e-15,
    -1.0315452007217279e-15,
    1.7102879714532746e-16,
    -2.782540740768007e-17,
    4.471468123242208e-18,
    -7.127234752505812e-19,
};

/// x f(x) on [8, 16]: Chebyshev series in u = 2x/8 - 3 (c_0 halved).
inline constexpr double kFCheb8[] = {
    0.9850062861961303,
    0.009303638942971015,
    -0.0021634736641022267,
    0.0004425502796993924,
    -8.397954636231438e-05,
    1.5159049899109342e-05,
    -2.640249267094625e-06,
    4.477594311862819e-07,
    -7.44051972918759e-08,
    1.2170683743445154e-08,
    -1.9664961495153294e-09,
    3.1471491230011853e-10,
    -4.999480040264503e-11,
    7.89714071667663e-12,
    -1.2421228438943384e-12,
    1.9476375802220235e-13,
    -3.047255807488568e-14,
    4.761028281635246e-15,
    -7.432867745934453e-16,
    1.1601066501615458e-16,
    -1.8109452241445557e-17,
    2.828288131554923e-18,
    -4.420474497255425e-19,
};

/// x^2 g(x) on [8, 16]: Chebyshev series in u = 2x/8 - 3 (c_0 halved).
inline constexpr double kGCheb8[] = {
    0.9575546113759502,
    0.02526254818515399,
    -0.0055719369748406435,
    0.0010710653347248385,
    -0.00018940333616537954,
    3.161108082273425e-05,
    -5.052223148704795e-06,
    7.803822532553702e-07,
    -1.1722014998096407e-07,
    1.7196207797469695e-08,
    -2.4710665227256954e-09,
    3.4848772171258e-10,
    -4.828006179022379e-11,
    6.571185756795555e-12,
    -8.777329769570994e-13,
    1.1477559814593746e-13,
    -1.4625212858343336e-14,
    1.8011443371792467e-15,
    -2.1114797210889857e-16,
    2.2838487574177762e-17,
    -2.105825426204545e-18,
};

/// x f(x) on [16, 32]: Chebyshev series in u = 2x/16 - 3 (c_0 halved).
inline constexpr double kFCheb16[] = {
    0.9959744976511093,
    0.0026266247369248763,
    -0.0006504742902996087,
    0.0001430020934831758,
    -2.9364203594540924e-05,
    5.764050181946694e-06,
    -1.0953871557865711e-06,
    2.0309752569410454e-07,
    -3.692969400652648e-08,
    6.6093772578834235e-09,
    -1.1674237942241256e-09,
    2.0392871856149665e-10,
    -3.528757024757825e-11,
    6.056699570689082e-12,
    -1.0322834744187395e-12,
    1.7486876908463615e-13,
    -2.9465781519025613e-14,
    4.9420887573906075e-15,
    -8.255541099512597e-16,
    1.37418850334315e-16,
    -2.2803897709035472e-17,
    3.7740447483716434e-18,
    -6.231513550545165e-19,
};

/// x^2 g(x) on [16, 32]: Chebyshev series in u = 2x/16 - 3 (c_0 halved).
inline constexpr double kGCheb16[] = {
    0.9881419786391349,
    0.007633091562355778,
    -0.0018567124732985203,
    0.0003994084526931768,
    -7.99700988736695e-05,
    1.5256054482226342e-05,
    -2.8089142893974626e-06,
    5.030978072493916e-07,
    -8.812123523666613e-08,
    1.5151421679582137e-08,
    -2.5643830931120153e-09,
    4.281567119399465e-10,
    -7.06402292888837e-11,
    1.1532633718926191e-11,
    -1.865187614777117e-12,
    2.9911702137523583e-13,
    -4.7601850426913014e-14,
    7.522360366713842e-15,
    -1.1810480475291799e-15,
    1.8431361691382462e-16,
    -2.8600830478430307e-17,
    4.4141823114139545e-18,
    -6.777298215310286e-19,
};

/// x f(x) on [32, 64]: Chebyshev series in u = 2x/32 - 3 (c_0 halved).
inline constexpr double kFCheb32[] = {
    0.9989719946853537,
    0.0006814279317392575,
    -0.0001723093058592266,
    3.8847413516794966e-05,
    -8.212324954457526e-06,
    1.6653935410364431e-06,
    -3.279792416383165e-07,
    6.319221760406694e-08,
    -1.1968914919739349e-08,
    2.2359191889465303e-09,
    -4.12953631068027e-10,
    7.553730146661728e-11,
    -1.3703423745121577e-11,
    2.468145559297303e-12,
    -4.417350806138307e-13,
    7.86158348494424e-14,
    -1.3921027308162907e-14,
    2.4539285492931856e-15,
    -4.307912021004239e-16,
    7.53435168910071e-17,
    -1.3132236198081528e-17,
    2.2817505429214916e-18,
    -3.9531515354988964e-19,
};

/// x^2 g(x) on [32, 64]: Chebyshev series in u = 2x/32 - 3 (c_0 halved).
inline constexpr double kGCheb32[] = {
    0.9969312491050234,
    0.0020265499496472414,
    -0.0005098514878026788,
    0.000114227933403702,
    -2.3968975131883557e-05,
    4.819322776529953e-06,
    -9.399984556310589e-07,
    1.7918198252886692e-07,
    -3.354175872948417e-08,
    6.1865638952451386e-09,
    -1.1270169062952745e-09,
    2.0314716033516646e-10,
    -3.6282197797358e-11,
    6.427703182747915e-12,
    -1.1305315777131754e-12,
    1.9755648034485e-13,
    -3.4319953481928955e-14,
    5.930260540681679e-15,
    -1.0196839163756862e-15,
    1.7453784034701586e-16,
    -2.97503866677939e-17,
    5.051312559633245e-18,
    -8.545545548824533e-19,
};

/// Ci(x)/(x - x0) on [1/2, 1], x0 = first zero of Ci: Chebyshev in u = 4x - 3.
inline constexpr double kCiChebHalf[] = {
    1.1708230491450433,
    -0.3190590905045208,
    0.03151033416817384,
    -0.003939208920089795,
    0.0005477176939187768,
    -7.867919358854845e-05,
    1.1601188471909266e-05,
    -1.7453466938449858e-06,
    2.666354143086016e-07,
    -4.122987881630954e-08,
    6.438269352951576e-09,
    -1.0135664727122126e-09,
    1.6065734807399644e-10,
    -2.56140086384916e-11,
    4.1042744569447455e-12,
    -6.605371005875623e-13,
    1.0671630305618944e-13,
    -1.7300033452356064e-14,
    2.8131073378353824e-15,
    -4.586842707535904e-16,
    7.497461433327752e-17,
    -1.228253959721957e-17,
    2.016273868713209e-18,
    -3.3160655953280414e-19,
};

/// Ci(x) on [1, 2]: Chebyshev in u = 2x - 3.
inline constexpr double kCiCheb1[] = {
    0.4256795662022323,
    0.03787433445126927,
    -0.045073432360724204,
    0.004856364786080085,
    -0.0004050318708902186,
    5.6470616386777346e-05,
    -8.533894311551635e-06,
    1.253748021810003e-06,
    -1.8770616265142258e-07,
    2.8628003403682606e-08,
    -4.420967637986656e-09,
    6.895613268657886e-10,
    -1.0845068171385223e-10,
    1.7175872812728744e-11,
    -2.736420092903692e-12,
    4.381957656206747e-13,
    -7.04836007019327e-14,
    1.1381716734766559e-14,
    -1.84430531742761e-15,
    2.9977841004341915e-16,
    -4.8862151562656264e-17,
    7.984209366373691e-18,
    -1.307606768634537e-18,
    2.1459551156136348e-19,
};

/// Ci(x)/(x - x1) on [2, 4], x1 = second zero of Ci: Chebyshev in u = x - 3.
inline constexpr double kCiCheb2[] = {
    -0.28932830799722103,
    0.0408588030269813,
    0.022063330164329233,
    -0.0025305453032185526,
    4.56263576550484e-06,
    -3.5276707959510267e-06,
    2.567069601693659e-06,
    -3.7041689729608775e-07,
    4.923265700705254e-08,
    -7.632572871037934e-09,
    1.2053621294480042e-09,
    -1.89294970764649e-10,
    2.992661345537976e-11,
    -4.764265159679411e-12,
    7.62438570668352e-13,
    -1.225644392695753e-13,
    1.9781190704970328e-14,
    -3.2038383780349182e-15,
    5.205373112952062e-16,
    -8.481164474169306e-17,
    1.3853562690115406e-17,
    -2.26812332112992e-18,
    3.72118890334374e-19,
    -6.116863104677723e-20,
};

/// First zero of Ci (DLMF 6.13), as hi + lo.
inline constexpr double kCiZero0Hi = 0.6165054856207163;
inline constexpr double kCiZero0Lo = -4.209920321433186e-17;

/// Second zero of Ci, as hi + lo.
inline constexpr double kCiZero1Hi = 3.3841804225511862;
inline constexpr double kCiZero1Lo = 1.972125462363411e-16;

/// exp(gamma), as hi + lo (gamma = Euler's constant).
inline constexpr double kExpGammaHi = 1.781072417990198;
inline constexpr double kExpGammaLo = -1.2758024019837578e-17;

/// pi/2, as hi + lo.
inline constexpr double kHalfPiHi = 1.5707963267948966;
inline constexpr double kHalfPiLo = 6.123233995736766e-17;

/// Euler's constant gamma.
inline constexpr double kEulerGamma = 0.5772156649015329;
// END GENERATED
// clang-format on

/// Horner evaluation of sum_k c[k] t^k.
template <std::size_t N>
inline double sici_horner(const double (&c)[N], double t) noexcept {
  double r = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) r = std::fma(r, t, c[k]);
  return r;
}

/// Clenshaw evaluation of c[0] + sum_{k>=1} c[k] T_k(u) (c[0] is stored already halved).
template <std::size_t N>
inline double sici_clenshaw(const double (&c)[N], double u) noexcept {
  const double u2 = 2.0 * u;
  double b1 = 0.0;
  double b2 = 0.0;
  for (std::size_t k = N - 1; k >= 1; --k) {
    const double b0 = std::fma(u2, b1, c[k] - b2);
    b2 = b1;
    b1 = b0;
  }
  return std::fma(u, b1, c[0] - b2);
}

/// gamma + ln x for 0 < x <= 1/2 (or any finite x > 0), accurate also where it is small: it is
/// ln(p) with p = x e^gamma held as an unevaluated sum p_hi + p_lo.
inline double sici_gamma_plus_log(double x) noexcept {
  if (x < 0x1p-1000) return std::log(x) + kEulerGamma;  // |result| > 690: no cancellation
  const double p = x * kExpGammaHi;
  const double p_lo = std::fma(x, kExpGammaHi, -p) + x * kExpGammaLo;
  return std::log(p) + p_lo / p;
}

/// g = p / x^2, with x^2 = xx + xx_lo held exactly (one rounding less than p / (x * x)).
inline double sici_over_square(double p, double x) noexcept {
  if (x < 0x1p500) {
    const double xx = x * x;
    const double xx_lo = std::fma(x, x, -xx);
    const double q = p / xx;
    return std::fma(-q, xx_lo / xx, q);
  }
  const double r = 1.0 / x;
  return (p * r) * r;  // the result is ~1/x^2: subnormal or zero here
}

/// f and g for x >= 1/2 (finite).
inline void sici_aux_large(double x, double& f, double& g) noexcept {
  if (x < 2.0) {
    if (x < 1.0) {
      const double u = 4.0 * x - 3.0;
      f = sici_clenshaw(kFChebHalf, u);
      g = sici_clenshaw(kGChebHalf, u);
    } else {
      const double u = 2.0 * x - 3.0;
      f = sici_clenshaw(kFCheb1, u);
      g = sici_clenshaw(kGCheb1, u);
    }
    return;
  }
  // From here on the fits and the asymptotic series give x f(x) and x^2 g(x).
  double pf = 0.0;
  double pg = 0.0;
  if (x < 64.0) {
    if (x < 8.0) {
      if (x < 4.0) {
        const double u = x - 3.0;
        pf = sici_clenshaw(kFCheb2, u);
        pg = sici_clenshaw(kGCheb2, u);
      } else {
        const double u = 0.5 * x - 3.0;
        pf = sici_clenshaw(kFCheb4, u);
        pg = sici_clenshaw(kGCheb4, u);
      }
    } else if (x < 16.0) {
      const double u = 0.25 * x - 3.0;
      pf = sici_clenshaw(kFCheb8, u);
      pg = sici_clenshaw(kGCheb8, u);
    } else if (x < 32.0) {
      const double u = 0.125 * x - 3.0;
      pf = sici_clenshaw(kFCheb16, u);
      pg = sici_clenshaw(kGCheb16, u);
    } else {
      const double u = 0.0625 * x - 3.0;
      pf = sici_clenshaw(kFCheb32, u);
      pg = sici_clenshaw(kGCheb32, u);
    }
  } else {
    // Asymptotic series in t = 1/x^2 (t only scales corrections below 2.5e-4, so r*r is ample).
    const double r = 1.0 / x;
    const double t = r * r;
    pf = sici_horner(kFAsymptotic, t);
    pg = sici_horner(kGAsymptotic, t);
  }
  f = pf / x;
  g = sici_over_square(pg, x);
}

// Every std::fma above is a call into libm unless the compiler may emit the fma instruction
// (__FMA__, e.g. -march=haswell); a call per Horner / Clenshaw step costs more than the step. On
// x86-64 with GCC or Clang, sici_aux_large therefore also exists compiled for CPUs with fma, with
// everything inlined so that each std::fma is the instruction, and is chosen at run time when the
// CPU has fma. The arithmetic, and so every result, is the same in both versions (fma is exact
// rounding in hardware and in libm).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__FMA__)
#define CW_SICI_FMA_DISPATCH 1
__attribute__((target("fma"), flatten)) inline void sici_aux_large_fma(double x, double& f,
                                                                       double& g) noexcept {
  sici_aux_large(x, f, g);
}

inline bool sici_cpu_has_fma() noexcept {
  // __builtin_cpu_init: the feature query may run before the constructors that set it up
  // (a static initializer of the caller's).
  static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("fma") != 0);
  return has;
}
#endif

/// sici_aux_large through the fastest exact-fma version this CPU runs.
inline void sici_aux_large_dispatch(double x, double& f, double& g) noexcept {
#if defined(CW_SICI_FMA_DISPATCH)
  if (sici_cpu_has_fma()) {
    sici_aux_large_fma(x, f, g);
    return;
  }
#endif
  sici_aux_large(x, f, g);
}

/// Si(x) for 0 < x < 2.
inline double sici_si_small(double x) noexcept { return x * sici_horner(kSiTaylor, x * x); }

/// Ci(x) for 0 < x < 4.
inline double sici_ci_small(double x) noexcept {
  if (x < 0.5) {
    const double t = x * x;
    return sici_gamma_plus_log(x) + t * sici_horner(kCinTaylor, t);
  }
  if (x < 1.0) {
    const double d = (x - kCiZero0Hi) - kCiZero0Lo;  // x - kCiZero0Hi is exact (Sterbenz)
    return d * sici_clenshaw(kCiChebHalf, 4.0 * x - 3.0);
  }
  if (x < 2.0) return sici_clenshaw(kCiCheb1, 2.0 * x - 3.0);
  const double d = (x - kCiZero1Hi) - kCiZero1Lo;  // exact first difference again
  return d * sici_clenshaw(kCiCheb2, x - 3.0);
}

/// Si(x) and Ci(x) for finite x > 0.
inline void sici_positive(double x, double& si, double& ci) noexcept {
  if (x < 4.0) {
    ci = sici_ci_small(x);
    if (x < 2.0) {
      si = sici_si_small(x);
      return;
    }
  }
  double f = 0.0;
  double g = 0.0;
  sici_aux_large_dispatch(x, f, g);
  const double s = std::sin(x);
  const double c = std::cos(x);
  // Si = pi/2 - (f cos x + g sin x); adding the tail of pi/2 first keeps the constant exact.
  si = kHalfPiHi + (kHalfPiLo - std::fma(f, c, g * s));
  if (x >= 4.0) ci = std::fma(f, s, -(g * c));
}

/// f(x) and g(x) for finite x > 0.
inline void sici_aux_positive(double x, double& f, double& g) noexcept {
  if (x >= 0.5) {
    sici_aux_large_dispatch(x, f, g);
    return;
  }
  // f = (pi/2) cos x + Ci sin x - Si cos x, with cos x = 1 - h, h = 2 sin^2(x/2): the terms of
  // d = -(pi/2) h + Ci sin x - Si cos x all have the sign of f - pi/2 < 0 here (Ci < 0 for
  // x < 0.6165), so f = pi/2 + d is free of cancellation and the constant stays exact.
  const double ci = sici_ci_small(x);
  const double si = sici_si_small(x);
  const double s = std::sin(x);
  const double c = std::cos(x);
  const double sh = std::sin(0.5 * x);
  const double h = 2.0 * sh * sh;
  const double d = std::fma(ci, s, -std::fma(kHalfPiHi, h, si * c));
  f = kHalfPiHi + std::fma(kHalfPiLo, c, d);
  // g = -Ci cos x + (pi/2 - Si) sin x: both terms are positive for x < e^-gamma.
  const double si_shift = (kHalfPiHi - si) + kHalfPiLo;  // pi/2 - Si = -si(x) (DLMF 6.2.10)
  g = std::fma(-ci, c, si_shift * s);
}

}  // namespace cw::detail
