//! How the flock is computed: the deliberate deviations from the authors' published code,
//! the numerics of the step and its measured performance. Documentation only: nothing to
//! import. The model itself (every parameter and where it comes from) is in
//! [the reference model](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md).
//!
//! # Scalars, lanes and determinism
//!
//! The scalar type is generic ([`Real`](crate::Real): `f32` or `f64`). The step evaluates agents and pairs
//! eight at a time in SIMD lanes ([`lanes`](crate::lanes): `wide::f32x8` for `f32`, plain arrays for `f64`)
//! with exact IEEE operations only (no fused multiply-add, no approximate reciprocals); its
//! exponential and bump are polynomials of its own and everything else is `libm` or exact, so a
//! `no_std` robot, a `std` simulator, an SSE2 and an AVX2 build all compute bit-identical flocks.
//!
//! # Deliberate deviations from the published code
//!
//! - **Synchronous update**: all agents read the same snapshot of the previous step (the
//!   published code updated agents in place, one after another). The result does not depend on
//!   storage order; permuting the agents permutes the result, bit for bit.
//!   [`FlockConfig::update`](crate::FlockConfig::update) =
//!   [`UpdateOrder::Sequential`](crate::UpdateOrder::Sequential) (or
//!   [`FlockConfig::published`](crate::FlockConfig::published)) restores the published order,
//!   agent by agent in place: it is what makes the flock's decision latencies at weak
//!   urgencies match the authors' C++ core (with only the temperature urgency at 0.22, its
//!   quorum after a median 1,266 steps against the core's 1,258, and 646 synchronously; the
//!   `latency` tests).
//! - **Minimum image everywhere** (the published code wrapped only one sign of a difference).
//! - **Virtual goals are tracked as a displacement** from the agent (reduced by its own motion),
//!   so the pull toward a goal is the straight vector even across the world's seam.
//! - **Exact neighbour sums**: each neighbour's lattice term and heading is truncated toward
//!   zero to a multiple of 2⁻ᵏ (an `i32`) and the integers are summed in `i64`. For the lattice
//!   force k = 28 in the reference model, from the bound |φ_α n_ij| ≤ max(a, b) · min(r, 1/√ε)
//!   so that no term can saturate (which would break the odd symmetry the all-pairs search
//!   relies on); for headings k = 24, so that 32 of them fit an `i32` lane. The sums are then
//!   independent of visiting order, so the grid and all-pairs searches give bit-identical
//!   flocks and permuting the agents permutes the result. The quanta, 3.7 × 10⁻⁹ and
//!   6 × 10⁻⁸, are at or below `f32` rounding (for `f64` flocks they are the precision of these
//!   sums).
//! - **Numerics of the field and the bump** (same model, cheaper evaluation): the central
//!   difference uses three exponentials per attractor instead of five
//!   (`g(d ± e_x) = g(d) e^{−w} A^{±1}`, within 1e-12 relative of the five direct samples in
//!   `f64`, and the five samples for agents within a unit of the half-world seam); the `f32`
//!   exponential is Cephes' reduction and degree-6 polynomial (within 2 ulp of libm, tested),
//!   `f64` uses libm's; Gaussian terms whose exponent is below the smallest normal number are
//!   flushed to zero (< 1.2e-38 × peak for f32); the factor `A − 1/A = −2 sinh(2 w d)` is
//!   sinh's Taylor polynomial where |2 w d| ≤ 1 (degree 11 in `f32`, 17 in `f64`, truncation
//!   below 2e-10 and 1e-17 relative; every agent of the reference world) and the exponential
//!   elsewhere; the bump's cosine is a Taylor polynomial of the
//!   sine (degree 13 in `f32`, 21 in `f64`, truncation below 7e-10 and 1.2e-18). Lattice
//!   sampling rounds positions ties-to-even (`(x + 1.5·2²³) − 1.5·2²³`); only coordinates
//!   exactly half-way between integers can differ from rounding half away from zero.
//! - **Large flocks start spread out**: up to 15 agents start in the configured square
//!   (±2 around (15, 30) in the reference model, unchanged bit for bit); each agent beyond the
//!   fifteenth adds one lattice cell, d² = 6.25 square units, to the square's area
//!   ([`FlockConfig::start_spread`](crate::FlockConfig::start_spread)), capped by the world.
//!   In ±2, 20,000 agents were all neighbours of each other (6.7 s per step) and 100,000
//!   never finished a step; now a 100,000-agent flock of the reference configuration in a
//!   world of side 1,000 starts in ±395, about 35 neighbours per agent, and steps in 68 ms
//!   (release build, this machine, `cargo run --release -p cogsis-examples --example
//!   big_flock`; 20,000 agents: 13 ms). The reference 60 × 60 world itself cannot hold that
//!   many sparsely: 100,000 agents there have about 6,000 neighbours each wherever they start
//!   (about 10 s per step).
//! - **Agents without neighbours** keep their average heading and virtual goal; the motive and
//!   lattice forces are off for them (as in the published code) and their shortest step is 0.1.
//! - **Habituation** reads the field at the context sampling point and updates the divisor before
//!   the multiplier is taken, in the same step.
//! - **Saturated strengths**: urgencies above `max_strength` (1e6) are clamped before they
//!   become attractor strengths, so no finite urgency can overflow the field.
//! - **A finite state for every valid configuration** (finite urgencies, any magnitudes; a
//!   property test draws configurations from subnormal and near-`MAX` corners): a force whose
//!   largest component is below 2⁻⁶⁴ is scaled up by 2⁶⁴ (exactly) before its direction is
//!   taken, so a subnormal force turns the agent instead of dividing by an overflowed
//!   reciprocal; a non-finite force (an overflowing sum of terms) leaves the heading as it is,
//!   as a zero force does; a step length of `0 · ∞` (no step gain, |u| beyond the type's range)
//!   is the shortest step; and a goal offset whose reduction by the step would overflow keeps
//!   its previous value. None of these paths is reached by ordinary parameters, whose results
//!   are bit for bit those of before. Steps far longer than the world (`max_step` near
//!   `f32::MAX`) stay finite, but wrapping such a coordinate onto the torus is not meaningful
//!   and may place the agent at 0.
//! - Headings are unit vectors; the turn toward the desired direction is bounded with dot and
//!   cross products against the precomputed cosine and sine of the largest turn (no atan2). A
//!   desired direction exactly opposite the heading turns counter-clockwise.
//!
//! # Performance
//!
//! `cargo bench -p cogsis-benches --bench flock`, criterion medians, on the 2-core Xeon
//! (Sapphire Rapids class) this project is developed on, default target (`x86-64`, SSE2 only),
//! load about 1 (single figures vary by ±10 %):
//!
//! | flock | search | step | project target |
//! |---|---|---|---|
//! | 15 agents, f32, one step from the compressed early state (all 105 pairs in range) | all pairs | **963, 953, 935 ns** | ≤ 1 µs: met |
//! | 15 agents, f32, a running flock (mean over the states it passes) | all pairs | **1.000, 1.00, 1.00 µs** | (at the target) |
//! | 15 agents, f64 (fixed state / running) | all pairs | 2.02 / 2.16 µs | |
//! | 100 agents, reference density | grid | 7.19, 7.01, 7.09 µs | |
//! | 1,000 agents, reference density | grid | **78.5, 76.0, 74.5 µs** | ≤ 100 µs: met |
//! | 10,000 agents, reference density | grid | **1.062, 1.097, 1.059 ms** | ≤ 2 ms: met |
//! | 1,000 / 10,000 agents, lattice density (36 neighbours each) | grid | 666 µs / 6.54 ms | |
//!
//! (Three rounds of the final build where three figures are given.)
//!
//! Scaling from 1,000 to 10,000 agents: exponent log₁₀(1.062 ms / 76.0 µs) = 1.15 (median
//! rounds). The
//! previous scalar implementation took 2.0-2.4 µs for 15 agents and 110-135 µs for 1,000 in
//! the same benchmark on this machine; the authors' C++ core takes 27 µs for 15 agents (28-29×
//! slower than this step). Built for `x86-64-v3` (AVX2: `RUSTFLAGS="-C target-cpu=x86-64-v3"`),
//! the lanes are 256 bits wide and the results are bit-identical: see the table below the list.
//!
//! How the step is evaluated (see [`flock`](crate::flock) and [`lanes`](crate::lanes)):
//! - **Agents in lanes**: the per-agent update (average heading, virtual goal, context force,
//!   habituation, bounded turn, step, wrap, occupancy) runs for eight agents at once in
//!   `wide::f32x8` lanes; every branch of the model is computed and selected per lane. The
//!   `f32` exponential and the bump are polynomials of this crate (the same operations in the
//!   lanes and in scalar code), `f64` lanes are plain arrays with libm.
//! - **Pairs in lanes**: the all-pairs search visits each unordered pair once; agent i meets
//!   eight later agents at a time (offsets, neighbourhood and lattice tests, heading sums and
//!   counts in i32 lanes); the pairs within the lattice range are packed into a stack batch of
//!   64 whose forces are evaluated eight at a time and then scattered (a packed batch beat
//!   evaluating the forces in place, which was measured twice and was 3-5 % slower).
//! - **Exact sums in fixed point** (see the deviations above), so lanes, grid and storage
//!   order cannot change a bit.
//! - **Shortcuts that change nothing**: no minimum image when the flock's bounding box spans at
//!   most half the world; in the context no image and no seam test when the lanes' bounding
//!   box is clear of an attractor's half-world seam (padding lanes repeat the first agent so
//!   they never spoil the box), and at the seam only the one wrapped sample is evaluated
//!   directly; no wrap when no lane leaves the world; row sums of the heading lanes by
//!   horizontal i32 adds; a flock whose bounding box fits in one neighbourhood takes its heading
//!   sums as the total minus one's own (exact), not pair by pair.
//! - Where the time goes (`perf`, 15 agents, before the sinh factor): the batch's pair forces
//!   26 %, the pair scan 25 %, the context 23 %, the rest of the update 18 % (fixed state);
//!   33 / 26 / 20 / 15 % for a flock compressed at an attractor. The sinh polynomial then took
//!   the context's two factor exponentials and divisions per attractor (5-6 %).
//! - Stack during one step, beyond `size_of`: about 3 KiB (snapshot tiles of 32 agents, the
//!   pair batch, the lane arrays) and, for an all-pairs [`Flock`](crate::Flock), 40 bytes per agent.
//! - Tried and **not kept**: forces in place for chunks whose lanes are all in range (3-5 %
//!   slower; a chunk batch summing in f64 lanes, 12-15 % slower: whole chunks waste lanes the
//!   packed batch does not), a branch-free packing of dense chunks (±2 %), 4 and 16 lanes instead of 8 (4 lanes: fewer instructions, same time, slower at
//!   1,000 agents; 16 lanes: 8 % slower), dispatching to an AVX2 copy of the step at run time
//!   (2-3 % faster; it needs `unsafe`, which the crate forbids), copying kept lanes into the
//!   batch as a block when they form a prefix (no gain).
//!
//! Built for `x86-64-v3` on the same machine (final build, right after the rounds above):
//!
//! | flock | default `x86-64` (three rounds) | `x86-64-v3` (two rounds) |
//! |---|---|---|
//! | 15 agents, fixed state | 963, 953, 935 ns | 890, 895 ns |
//! | 15 agents, running | 1.000, 1.00, 1.00 µs | 944, 937 ns |
//! | 1,000 agents | 78.5, 76.0, 74.5 µs | 72.8, 73.3 µs |
//!
//! The machine is noisy (rounds of the same binary differed by up to 40 % during this work);
//! AVX2 gains 5-7 % here, with bit-identical results.
//!
//! A later round (issue 12, the running flock toward ≤ 0.6 µs), bit-identical, state hashes
//! unchanged: context samples of at most four agents in a four-lane pack (`lanes::F32x4`; 2.4
//! agents a step need one), the diagonal batch filled in place and its partner slots folded
//! once a step, its force loop specialised for a = b, the lane update evaluating one side of
//! a condition that holds in all of its live lanes or in none (the turn's rotation, the
//! isolated-agent and tiny-force cases; not for the grid's scattered blocks, nor for f64's
//! plain arrays), one max/min instruction for the force's largest component and the step's
//! bound. Running 15-agent f32 step: 9,429 → 8,027 instructions (callgrind), 821 → 746 ns
//! (fastest of 160 rounds of 20,000 steps, both builds alternating, load about 3); f64 1,682 →
//! 1,541 ns; sequential 2,288 → 2,257 ns; 1,000 and 10,000 agents unchanged in instructions
//! (−0.1 %). The target is not met. Where the running step's time goes now (each phase run
//! twice in an instrumented build, the difference timed; rough under load): the batch's forces
//! and their sums about 250 ns, the diagonal scan and packing about 110 ns, the two lane
//! updates about 60 ns, the occupancy count about 45 ns. Tried and not kept in that round:
//! packing the diagonal's pairs without a branch (more instructions and 5 % slower: the loop
//! over kept lanes mispredicts about once a diagonal, but does less), all forces first and the
//! sums after (3 % slower: the sums fill the force chain's latency), a batch large enough for
//! one flush (no gain), per-chunk image tests instead of the occupancy's bounding box (no
//! gain).
//!
//! A third round (issue 12, 2026-12-18), on a quiet machine: `flock/step/running/f32/15`
//! 745 and 764 ns (criterion medians, two rounds), 8,082 instructions a step (callgrind);
//! built for `x86-64-v3`, 744 and 709 ns in the same run. Instructions a step by phase (each
//! phase kept out of line in an instrumented build; the total grows to 8,544): the batch's
//! forces and their sums 2,182, the diagonal scan and its packing 1,943, the rest of the small
//! step (snapshot, heading terms, sums, write-back) 1,409, the context samples 1,130 (0.82
//! evaluations of the four-lane pack a step, for 2.4 agents), the two lane updates 1,026, the
//! occupancy count 470, clearing the stack arrays 112. Tried and not kept, each bit-identical:
//! the occupancy counted in the update loop through the image (+2 % instructions, no faster),
//! packing each chunk's kept pairs through a table of lane orders with the force loop always
//! eight lanes wide (+8 % instructions, no faster), evaluating the batch's whole chunks after
//! every diagonal so that the scan fills the force chain's latency (5-8 % slower), and the step
//! compiled with AVX2 enabled behind a run-time check (no faster: `wide` picks its 256-bit
//! code when the crate is compiled, so the enabled function runs the same 128-bit code; it
//! also needs `unsafe`). No phase holds the 20 % the ≤ 0.6 µs target needs, and each is
//! already close to the work it must do in exact IEEE operations at the baseline `x86-64`
//! (SSE2): the target is not met.
