// fingerprint() of plant_crown_fingerprint.hpp on the thin-disc plant of commit 28efd0f (before round
// tyres), default data set, printed with %a (g++ 12, x86-64, Debian's Simbody 3.7). 4 x 38 instantaneous
// values, then 16 + 2 of the run. Regenerate from an unmodified checkout of 28efd0f, from this tree's root
// (W: a scratch worktree; T: the one-case test that prints):
//   W=scratch/fp_28efd0f T=tests/reference_sim/plant_crown_fingerprint_print.cpp; git worktree add $W 28efd0f
//   cp tests/reference_sim/plant_crown_fingerprint.hpp tests/reference_sim/plant_crown_test_thin_disc.inc $W/tests/reference_sim/
//   printf '%s\n' '#define BOOST_TEST_MODULE plant_crown_fingerprint_print' '#include <boost/test/unit_test.hpp>' '#include "plant_crown_fingerprint.hpp"' 'BOOST_AUTO_TEST_CASE(print) { BOOST_TEST(moto::test::print_fingerprint_if_asked()); }' > $W/$T
//   echo 'moto_add_sim_test(plant_crown_fingerprint_print)' >> $W/tests/reference_sim/CMakeLists.txt
//   cmake -S $W -B $W/build -DCMAKE_BUILD_TYPE=Release && cmake --build $W/build --target plant_crown_fingerprint_print
//   MOTO_PRINT_FINGERPRINT=$PWD/tests/reference_sim/plant_crown_test_thin_disc.inc $W/build/tests/plant_crown_fingerprint_print
//   git worktree remove --force $W
// After a deliberate change to the thin-disc plant, regenerate from the new commit instead (this tree):
//   MOTO_PRINT_FINGERPRINT=$PWD/fp.inc build/tests/plant_crown_test --run_test=zero_crown_is_the_thin_disc_plant_bit_for_bit
//   (then move fp.inc over tests/reference_sim/plant_crown_test_thin_disc.inc)
-0x1.a2d21d606078p-6, 0x1.006191f07f2c8p-2, 0x1.541a04b4a268p+1, -0x1.5665df5df7522p+2,
0x1.322f416a8dbcp+4, 0x1.1816cca6037aep+3, 0x1.bc6da5e637c1p+4, -0x1.d524d6b40e6a9p+6,
-0x1.77186566af72bp+10, -0x1.ef2f632ac49dfp+9, 0x1.9e8d0ace8959ep+17, -0x1.fa74391e0ac9cp+16,
0x1.be53ed070239dp+17, -0x1.3040eb8a6b4cbp+18, -0x1.bd76dd849043bp+8, 0x1.5a402028dfb26p+8,
-0x1.50ac2f04a63cp-7, 0x1.ba0d657e3fdfdp-6, 0x1.d423a65e6a46p-3, -0x1.b644b4d544827p-2,
0x1.62bbee844c052p+7, 0x1.5663cdc862244p+10, -0x1.be9993552b263p+8, 0x1.5af82ad35af68p+8,
0x0p+0, -0x1.3590197cfed65p-6, -0x1.ed052f579ced8p-9, -0x1.0e297bbb83396p-1,
-0x1.58033dbdaae2bp+9, -0x1.1edbae652ca18p+9, 0x1.2fp+8, 0x1.2fp+8,
0x1.4cf7530ee8c7p+6, 0x1.cb37f8655d6d9p+6, 0x1.5d6236295276cp+0, 0x1.ef9db22d0e55ep-2,
0x1.46a7ef9db22d2p-1, 0x1.8f3854e1e2e4cp+17, -0x1.bcaf82295346p-2, 0x1.7d745d59f86a4p-1,
0x1.7bbb44858944cp-1, -0x1.52752c349a2bfp+2, 0x1.457bc4fb36c12p+4, 0x1.5da547af81456p+1,
0x1.76532ed94a0f8p+4, -0x1.21ba31b39ba5cp+6, -0x1.b5bfd30539f11p+9, 0x1.22a7a9040aafp+9,
0x1.45bae70ae1442p+19, 0x1.f345336b34107p+19, 0x1.2b22054b87f6fp+16, -0x1.726f33e11c37dp+14,
0x1.1442e3effcabcp+7, -0x1.062a19be3cf3ap+8, -0x1.99274ded4028p-9, 0x1.36c6148e978eap-4,
0x1.956212f446d3dp-3, -0x1.0311cf842c305p-2, 0x1.30792b4e59daep+9, 0x1.76176992d6895p+10,
0x1.16a47a2050788p+7, -0x1.06d34f0b3c5a2p+8, 0x0p+0, 0x1.a0301f5d87ccbp-5,
0x1.964027083b1ffp-6, -0x1.377d82eb76b7ap-2, 0x1.6aac4aeb9aedcp+10, 0x1.d81566436db4ap+7,
0x1.2fp+8, 0x1.2fp+8, 0x1.066086cae657p+6, 0x1.cb3389ffc4ce4p+6,
0x1.5d62362952768p+0, 0x1.ef9db22d0e56p-2, 0x1.46a7ef9db22d1p-1, 0x1.69f1bca6ddd61p+14,
-0x1.7ad576df36b52p-1, -0x1.8c3a6862248d1p-1, -0x1.5b257bbe85f8bp+1, -0x1.7bf0a58888bcdp+3,
0x1.3a0fd5b3cc9a5p+5, 0x1.25e425c9de06fp+5, 0x1.2a0546658c774p+2, -0x1.3f09addd7a1a6p+6,
-0x1.30dab63a156ccp+9, -0x1.e4dc300eeececp+9, 0x1.2e9404d6e710dp+20, 0x1.9dce583a60541p+18,
-0x1.3a5592d3507d4p+19, -0x1.7549c8f18a5bp+11, 0x1.904bdccd2db2cp+8, -0x1.28f452711ce3dp+8,
0x1.e926436d1dfcp-8, -0x1.21f61eca28061p-6, -0x1.42e22bcafe1e3p-2, -0x1.a6493978d46a7p-2,
-0x1.8e738ad4e60d3p+5, -0x1.e451214c3565p+10, 0x1.916371d33552ap+8, -0x1.29d4a9663d163p+8,
0x0p+0, -0x1.6e81b72ce5052p-10, -0x1.622b898cd7095p-5, -0x1.3e29bb9a9fe92p-2,
-0x1.5efc46f0373ddp+5, -0x1.1bbb205c57ae8p+10, 0x1.2fp+8, 0x1.2fp+8,
0x1.09db9cc551116p+6, 0x1.cb3b7e10a3f6ep+6, 0x1.5d6236295276bp+0, 0x1.ef9db22d0e56p-2,
0x1.46a7ef9db22d1p-1, 0x1.aa6e835b77bc2p+18, -0x1.7d11c8daace66p-1, 0x1.7a43dd935bb48p-1,
0x1.2edb8a762a064p+1, -0x1.2a86cc7f8c084p+0, 0x1.e3989f6ed6b5cp+4, -0x1.fb5b2762a01c9p+4,
-0x1.c4a43a5a5f6ccp+3, 0x1.e92a61065d458p+6, -0x1.d37c43eeb8cf5p+8, -0x1.3503f6cf690d8p+10,
-0x1.e46290e9a98aep+21, -0x1.3e65859d700efp+22, 0x1.0bb0f47aef813p+15, -0x1.28d2d69c1daa2p+17,
-0x1.9d0f381e244b6p+8, -0x1.3fbec9ec908b1p+8, -0x1.071b9bf2cd38p-9, -0x1.0c0da8774526cp-4,
-0x1.c062ee9721d72p-5, 0x1.d4f404dcb87d4p-3, -0x1.720bba37e2afp+10, -0x1.68892efbd658fp+9,
-0x1.9be0ead20e3c7p+8, -0x1.3f0fb902016dbp+8, 0x0p+0, -0x1.17a491d5018b9p-4,
0x1.0e434090cab05p-8, 0x1.1032ad436f241p-2, -0x1.bb26e7650bbfap+10, 0x1.fd38642f0b95ep+7,
0x1.2fp+8, 0x1.2fp+8, 0x1.fb22d611fff22p+5, 0x1.cb328ba58f983p+6,
0x1.5d6236295276ap+0, 0x1.ef9db22d0e562p-2, 0x1.46a7ef9db22d2p-1, 0x1.8f710af3115d9p+18,
-0x1.73cbd6fb5a401p-8, 0x1.2601f634611fcp-5, -0x1.7506fd3646289p-10, 0x1.639309d33da15p+4,
0x1.5e8cea4d0c4f4p-5, -0x1.18d9eeaedbfa4p-4, -0x1.12d0ab7ea702fp-5, 0x1.79771121207c8p-5,
0x1.3b39d4ed21346p+6, 0x1.2c0ad252e9f6p+6, 0x1.b6be37f255e4fp-5, 0x1.73e0cadf2399bp+6,
-0x1.d76a09cf4d04bp+5, -0x1.a57a1a2890839p+6, 0x1.638f059d4ead9p+3, 0x1.20d9e2e2c7fc7p-6,
0x1.3b367751c2166p+5, 0x1.2c0745ba0704p+5,
