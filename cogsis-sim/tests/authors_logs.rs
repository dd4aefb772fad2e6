//! The analysis of the authors' published simulation, reproduced on their own
//! logs: each log line is one run's wall-clock survival in nanoseconds (the published
//! simulation had no simulated clock). The paper's conflict figure uses all 26 runs per arm;
//! its homeostasis figure the last 25 of the 52 logged (R's `tail(25)`); p is R's exact
//! `wilcox.test`. The values below are the authors' logs, as data.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::stats::{Method, mann_whitney, median, vargha_delaney_a};

const CONFLICT_THRESHOLD: [u64; 26] = [
    347299306105,
    363926824026,
    285978792032,
    387059259413,
    312438849276,
    226506262707,
    359206734380,
    357524320046,
    586228907837,
    348783583218,
    322953972847,
    375348609350,
    336251856263,
    363600943924,
    349690715665,
    346413474508,
    423747559725,
    440382368120,
    413735850877,
    444631904609,
    325808276232,
    302670124735,
    322790670374,
    346603477129,
    276481810689,
    289481677222,
];
const CONFLICT_CDM: [u64; 26] = [
    1500881291665,
    452405835014,
    563787219524,
    279523013290,
    1399549624022,
    1453730819978,
    112737235303,
    494902016783,
    260425908498,
    349160593853,
    978945090097,
    555145436017,
    800708457645,
    256129904577,
    545437350629,
    253407153381,
    723935629425,
    583100937798,
    436394081751,
    477977188897,
    495912254779,
    263384947038,
    562556722832,
    598068098727,
    648393282146,
    627460572464,
];
const HOMEOSTASIS_THRESHOLD: [u64; 52] = [
    42620133045,
    62845647933,
    57105181910,
    56352723147,
    78148591129,
    61024657005,
    60223324294,
    97714597503,
    64837650100,
    108646804492,
    92935388593,
    116533114419,
    87782411754,
    74011766437,
    47768546266,
    146818918107,
    59117157566,
    71811523588,
    46742323196,
    99492779557,
    65541576410,
    65077392107,
    48142234350,
    54899005033,
    43157273138,
    70393620319,
    73423556012,
    45585852080,
    67800519846,
    100422473007,
    62434254665,
    57217710461,
    41220248955,
    55437735448,
    61875002551,
    56071278310,
    41333926180,
    74953208017,
    57086521859,
    70223072015,
    56993418924,
    70951643181,
    62107196575,
    41301135505,
    61425761129,
    69483816057,
    61378115045,
    41424733972,
    74894010283,
    61523478295,
    99352244023,
    70224922407,
];
const HOMEOSTASIS_CDM: [u64; 52] = [
    66209689149,
    99674270630,
    84368455456,
    282566354754,
    100456739631,
    74490652678,
    122767172926,
    73054740938,
    164564895892,
    114966938349,
    325421504159,
    119715403585,
    123877601186,
    235829447769,
    210338322110,
    254375650315,
    338882588135,
    91687495705,
    111842521100,
    60607175341,
    310552098572,
    181611324692,
    40651970619,
    137030098207,
    116386517355,
    78102442341,
    40592106921,
    44800518231,
    114210382742,
    44592070613,
    503939001341,
    66331424457,
    125217326980,
    72521594467,
    77964755389,
    227434087754,
    195059817404,
    85569158802,
    60284658612,
    59892238436,
    41302856381,
    79211564951,
    149248878118,
    110721229621,
    241260955861,
    103126964002,
    72677858357,
    386921445283,
    162924074536,
    413053134704,
    40998946265,
    40710579061,
];

fn minutes(ns: &[u64]) -> Vec<f64> {
    ns.iter().map(|&n| n as f64 / 6e10).collect()
}

#[test]
fn conflict_figure_all_26() {
    let (cdm, thr) = (minutes(&CONFLICT_CDM), minutes(&CONFLICT_THRESHOLD));
    let mw = mann_whitney(&cdm, &thr).unwrap();
    assert_eq!(mw.method, Method::Exact);
    assert!((mw.p - 0.0023).abs() < 0.0001, "{}", mw.p);
    let a = vargha_delaney_a(&cdm, &thr).unwrap();
    assert!((a - 0.743).abs() < 0.001, "{a}");
    assert!((median(&cdm) / median(&thr) - 1.581).abs() < 0.001);
}

#[test]
fn homeostasis_figure_is_the_last_25_of_52() {
    let tail = |v: &[u64]| minutes(&v[v.len() - 25..]);
    let (cdm, thr) = (tail(&HOMEOSTASIS_CDM), tail(&HOMEOSTASIS_THRESHOLD));
    let mw = mann_whitney(&cdm, &thr).unwrap();
    assert_eq!(mw.method, Method::Exact);
    assert!((mw.p - 0.0045).abs() < 0.0001, "{}", mw.p);
    let a = vargha_delaney_a(&cdm, &thr).unwrap();
    assert!((a - 0.731).abs() < 0.001, "{a}");
    assert!((median(&cdm) / median(&thr) - 1.391).abs() < 0.001);
    // On all 52 the advantage is larger.
    let (all_c, all_t) = (minutes(&HOMEOSTASIS_CDM), minutes(&HOMEOSTASIS_THRESHOLD));
    assert!((median(&all_c) / median(&all_t) - 1.787).abs() < 0.001);
    assert!((vargha_delaney_a(&all_c, &all_t).unwrap() - 0.770).abs() < 0.001);
}
