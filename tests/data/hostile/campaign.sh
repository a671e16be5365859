#!/usr/bin/env bash
# Hostile-input campaign of issue 14: malformed and extreme command lines and files for every
# command, each run under a 10 s timeout and a 4 GB address-space limit.
#
# Usage (from the repository root, after `cargo build --release`):
#
#     tests/data/hostile/campaign.sh [path/to/cauer] > campaign.txt
#
# The binary defaults to `$CARGO_TARGET_DIR/release/cauer` (else `target/release/cauer`). The
# inputs are generated into a temporary directory (removed at the end) by this script alone,
# so a run is reproducible. It prints one table row per input:
#
#     family | case | exit | seconds | max RSS MB | verdict | first line of stderr
#
# The verdict is `BAD` when the command timed out (exit 124), was killed (137, the memory
# limit), aborted or panicked (134, 101, or `panicked` / `overflowed` in stderr), or printed a
# number that is not finite (`NaN`, `inf`) on stdout, or printed what `FORBID` forbids; `ok` otherwise (a refusal with exit status
# 1 or 2 is ok: it is a named error). The last lines count the inputs, the bad ones and the
# worst time and memory. Exit status: 0 when no input is bad, 1 otherwise.
#
# The families are the twelve of issue 14: 1 stack depth, 2 plots, 3 size limits,
# 4 exponential time, 5 diagnostics, 6 wrong results, 7 limits, 8 located errors, 9 `--out`,
# 10 closed stdout, 11 byte-order mark, 12 exit statuses.

set -u
BIN=${1:-${CARGO_TARGET_DIR:-target}/release/cauer}
BIN=$(realpath "$BIN")
TIMEOUT=${TIMEOUT:-10}
MEMORY_KB=${MEMORY_KB:-4000000}
W=$(mktemp -d /tmp/cauer-campaign.XXXXXX)
trap 'chmod -R u+w "$W"; rm -rf "$W"' EXIT

total=0
bad=0
worst_time=0
worst_time_case=""
worst_mem=0
worst_mem_case=""

# Runs one case: `run FAMILY NAME [--pipe] ARGS...`; with `--pipe`, stdout goes through
# `head -c 1` (a reader that closes the pipe at once).
run() {
    local family=$1 name=$2
    shift 2
    local pipe=0
    if [ "$1" = "--pipe" ]; then
        pipe=1
        shift
    fi
    local out="$W/out" err="$W/err" tim="$W/time"
    if [ $pipe = 1 ]; then
        (
            ulimit -v "$MEMORY_KB"
            /usr/bin/time -f "%e %M" -o "$tim" timeout "$TIMEOUT" "$BIN" "$@" 2>"$err" | head -c 1 >"$out"
            exit "${PIPESTATUS[0]}"
        )
    else
        (
            ulimit -v "$MEMORY_KB"
            /usr/bin/time -f "%e %M" -o "$tim" timeout "$TIMEOUT" "$BIN" "$@" >"$out" 2>"$err"
        )
    fi
    local code=$?
    local secs mem
    secs=$(tail -1 "$tim" | awk '{print $1}')
    mem=$(tail -1 "$tim" | awk '{printf "%.0f", $2/1024}')
    local verdict=ok
    case $code in 124 | 134 | 137 | 101 | 139) verdict=BAD ;; esac
    if grep -q -E "panicked|overflowed its stack|memory allocation" "$err"; then verdict=BAD; fi
    # `F(inf) = inf` and `F(0) = inf` state limits of an improper function or at a pole: not
    # results. Any other `inf` or `NaN` on stdout is.
    if sed -E 's/F\(0\) = -?inf//g; s/\(inf\)( = -?inf)?//g; s/-> inf//g; s/"inf"//g' "$out" 2>/dev/null | grep -q -E -w "NaN|inf"; then
        verdict=BAD
    fi
    # `FORBID=REGEX run ...`: a case whose output must not match REGEX (a wrong verdict that the
    # exit status cannot show, such as an exactly stable pole called marginal).
    if [ -n "${FORBID:-}" ] && cat "$out" "$err" | grep -q -E "$FORBID"; then verdict=BAD; fi
    local first
    first=$(grep -v '^\s*$' "$err" | head -1 | cut -c1-110)
    printf '%-2s | %-44s | %4s | %6s | %6s | %-3s | %s\n' "$family" "$name" "$code" "$secs" "$mem" "$verdict" "$first"
    total=$((total + 1))
    [ $verdict = BAD ] && bad=$((bad + 1))
    if awk -v a="$secs" -v b="$worst_time" 'BEGIN{exit !(a>b)}'; then
        worst_time=$secs
        worst_time_case="$family $name"
    fi
    if [ "$mem" -gt "$worst_mem" ]; then
        worst_mem=$mem
        worst_mem_case="$family $name"
    fi
}

# Writes a `.bg` file `$W/NAME.bg` from stdin.
bg() { cat >"$W/$1.bg"; }
# A string of N copies of TEXT joined by SEP.
rep() { awk -v n="$1" -v t="$2" -v s="$3" 'BEGIN{for(i=0;i<n;i++){if(i)printf "%s",s; printf "%s",t}}'; }

printf '%-2s | %-44s | %4s | %6s | %6s | %-3s | %s\n' "#" "case" "exit" "s" "MB" "ok?" "first line of stderr"

# ---- 1. Stack depth: long chains and deep nesting --------------------------------------------
run 1 "tf 50000 subtractions" tf "$(rep 50000 s -)"
run 1 "tf 30000 products of s" tf "$(rep 30000 s '*')"
run 1 "tf 30000 divisions" tf "$(rep 30000 2 /)"
run 1 "tf 100000 unary minus" tf -- "$(rep 100000 - '')s"
run 1 "tf 60000-deep parentheses" tf "$(rep 60000 '(' '')s$(rep 60000 ')' '')"
run 1 "tf 2000-deep parens around sums" tf "$(rep 2000 '(1+' '')s$(rep 2000 ')' '')"
run 1 "tf flat 900-term polynomial" tf "$(awk 'BEGIN{for(k=0;k<900;k++){if(k)printf "+"; printf "(%d)*s^%d",k%5+1,k}}')"
run 1 "pfe 20000-term chain" pfe "$(rep 20000 1 +)/s"
run 1 "passivity 20000-term chain" passivity "$(rep 20000 s +)"
run 1 "realize 20000-term chain" realize "$(rep 20000 1 +)+s"
run 1 "reduce 20000-term chain" reduce "1/($(rep 20000 1 +)+s)" --order 1
run 1 "twoport series of 20000 terms" twoport "series($(rep 20000 s +))"
run 1 "synthesize desired 20000 terms" synthesize "series(X)" "shunt(1/(s+1))" --form z --entry 11 --desired "$(rep 20000 s +)"
printf 'cauer 1\nparam a = %s\n' "$(rep 40000 1 '*')" | bg chain_check
run 1 "check param of 40000 products" check "$W/chain_check.bg"
printf 'cauer 1\nparam Z = %s\ncheck passivity Z\n' "$(rep 30000 s -)" | bg chain_run
run 1 "run passivity of 30000 differences" run "$W/chain_run.bg"
printf 'cauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n I m = %s\n bond F -> v ; bond v -> m\n}\n' "$(rep 30000 1 +)" | bg chain_state
run 1 "state element value of 30000 sums" state "$W/chain_state.bg"
printf 'cauer 1\nparam L = 1 H\nchain c domain electrical {\n series %s\n shunt 1/L\n}\n' "$(rep 30000 L*s +)" | bg chain_tm
run 1 "tmatrix section of 30000 sums" tmatrix "$W/chain_tm.bg"

# ---- 2. Plots: extreme magnitudes and ranges -------------------------------------------------
plot() {
    printf 'cauer 1\nparam Z = %s\nplot %s Z\n' "$2" "$3" | bg "plot_$1"
    run 2 "run plot $3 of $2" run "$W/plot_$1.bg" --out "$W/plot_$1_out" -q
}
plot a "1e308*s" bode
plot b "1e-300/s^20" bode
plot c "1e300/(s+1)" nyquist
plot d "1/(s+1e-300)" step
plot e "1/(s+1e300)" step
plot f "(s+1e300)/(s+1e-300)" poles
plot g "1e-300*s^40+1" bode
plot h "1/(s^2+1)" nyquist
plot i "s^500/(s+1)^500" bode
plot j "1e300*s^3/(s+1)^2" step

# ---- 3. Size limits: nesting, chains, orders, durations --------------------------------------
run 3 "tf ((s+1)^999)^999" tf "((s+1)^999)^999"
run 3 "tf (s^999)^-999" tf "(s^999)^-999"
run 3 "tf s^(2^40)" tf "s^(2^40)"
run 3 "tf 1e99999" tf "1e99999*s"
run 3 "tf 1e-99999" tf "1e-99999*s+1"
{
    printf 'cauer 1\nparam p0 = s + 1\n'
    for k in $(seq 1 30); do printf 'param p%d = p%d*p%d\n' "$k" $((k - 1)) $((k - 1)); done
} | bg doubling
run 3 "check 30 doubling parameters" check "$W/doubling.bg"
{
    printf 'cauer 1\nparam p0 = s + 2\n'
    for k in $(seq 1 40); do printf 'param p%d = p%d + p%d*s\n' "$k" $((k - 1)) $((k - 1)); done
    printf 'param Z = 1/p40\nplot bode Z\n'
} | bg growing
run 3 "run 40 chained parameters" run "$W/growing.bg"
printf 'cauer 1\nmodel m\nchain c domain rotational {\n shunt unknown Ya\n series 1 + s\n}\nsynthesize Ya in c such that effort(port1)/flow(port1) = bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = 100000)\n' | bg bandreject
run 3 "run bandreject n = 100000" run "$W/bandreject.bg"
printf 'cauer 1\nmodel m\nchain c domain rotational {\n shunt unknown Ya\n series 1 + s\n}\nsynthesize Ya in c such that effort(port1)/flow(port1) = bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = 1e30)\n' | bg bandreject2
run 3 "check bandreject n = 1e30" check "$W/bandreject2.bg"
run 3 "simulate sea-state --duration 1e12" simulate sea-state --duration 1e12
run 3 "simulate sea-state --duration 1e308" simulate sea-state --duration 1e308
run 3 "simulate full-sweep --hold 1e9" simulate full-sweep --hold 1e9
run 3 "reduce --order 1000000" reduce "1/((s+1)*(s+2)*(s+3))" --order 1000000
FORBID="marginally stable|j on the imaginary axis" run 3 "reduce degree-900 denominator" reduce "1/(s+1)^900" --order 2
run 3 "realize degree 800" realize "(s+1)^800/(s+2)^800"
run 3 "realize degree 20 (at the limit)" realize "(s+1)^20/(s+2)^20"
run 3 "realize RC function of degree 20" realize "$(awk 'BEGIN{printf "("; for(k=1;k<=20;k++){if(k>1)printf "*"; printf "(s+%d)",2*k-1}; printf ")/("; for(k=1;k<=20;k++){if(k>1)printf "*"; printf "(s+%d)",2*k}; printf ")"}')"
run 3 "realize RC function of degree 40" realize "$(awk 'BEGIN{printf "("; for(k=1;k<=40;k++){if(k>1)printf "*"; printf "(s+%d)",2*k-1}; printf ")/("; for(k=1;k<=40;k++){if(k>1)printf "*"; printf "(s+%d)",2*k}; printf ")"}')"
run 4 "passivity s^22" passivity "s^22"
run 4 "passivity (s^30+1)/(s^2+1)" passivity "(s^30+1)/(s^2+1)"
run 3 "twoport 120 sections (at the limit)" twoport $(for k in $(seq 1 60); do printf 'series(s) shunt(1) '; done)
run 3 "twoport 5000 sections" twoport $(for k in $(seq 1 2500); do printf 'series(s) shunt(1) '; done)
{
    printf 'cauer 1\nparam L = 1 H\nparam G = 1 S\nchain c domain electrical {\n'
    for k in $(seq 1 3000); do printf ' series L*s\n shunt G\n'; done
    printf '}\n'
} | bg long_chain
run 3 "tmatrix chain of 6000 sections" tmatrix "$W/long_chain.bg"
awk 'BEGIN{print "w,re,im"; for(i=0;i<200000;i++){w=0.01*exp(i*1e-4); printf "%.17g,%.17g,%.17g\n", w, 1/(1+w*w), -w/(1+w*w)}}' >"$W/big.csv"
run 3 "fit 200000 samples" fit "$W/big.csv" --order 4
awk 'BEGIN{print "w,re,im"; for(i=0;i<50;i++){w=0.1*exp(i*0.1); printf "%.17g,%.17g,%.17g\n", w, 1/(1+w*w), -w/(1+w*w)}}' >"$W/small.csv"
run 3 "fit --order 100000" fit "$W/small.csv" --order 100000
run 3 "fit --max-order 1000000" fit "$W/small.csv" --tol 1e-300 --max-order 1000000

# ---- 4. Exponential time on ordinary inputs --------------------------------------------------
printf 'cauer 1\nparam Z = (s+1)^60/(s+2)^60\n' | bg gcd60
run 4 "check (s+1)^60/(s+2)^60" check "$W/gcd60.bg"
printf 'cauer 1\nparam K = 3\nparam Z = (K*s+1)^999\n' | bg power999
run 4 "check param Z = (K*s+1)^999, K = 3" check "$W/power999.bg"
printf 'cauer 1\nparam K -> inf\nparam Z = (K*s+1)^30/(K+s)^30\ncheck passivity Z\n' | bg sympower
run 4 "run (K*s+1)^30/(K+s)^30, K -> inf" run "$W/sympower.bg"
printf 'cauer 1\nparam a = 1\nparam b = 2\nparam c = 3\nparam Z = ((a*s+b)*(b*s+c))^12/((c*s+a)*(a*s+c))^12\ncheck passivity Z\n' | bg multi
run 4 "run product of powers in 3 parameters" run "$W/multi.bg"
run 4 "passivity 1/(s^40+s+1)" passivity "1/(s^40+s+1)"
run 4 "passivity (s^60+1)/(s^60+s+1)" passivity "(s^60+1)/(s^60+s+1)"
run 4 "pfe 1/(s^40+s+1)" pfe "1/(s^40+s+1)"
run 4 "pfe 1/((s+1)^30*(s^2+1)^10)" pfe "1/((s+1)^30*(s^2+1)^10)"
run 4 "tf (2*s+1)^999" tf "(2*s+1)^999"
run 4 "tf (s+1)^500/(s+2)^500" tf "(s+1)^500/(s+2)^500"
run 4 "realize brune degree 12" realize "(s^12+3*s^11+s+1)/(s^12+2*s^11+s+3)" --form brune
run 4 "realize bott_duffin biquadratic" realize "(s^2+s+1)/(s^2+s+4)" --form bott_duffin
run 4 "reduce degree 200" reduce "1/($(awk 'BEGIN{for(k=1;k<=200;k++){if(k>1)printf "*"; printf "(s+%d)",k}}'))" --order 3
run 4 "synthesize with degree-30 desired" synthesize "series(X)" "shunt(1/(s+1))" --form z --entry 11 --desired "(s+1)^30/(s+2)^29"
{
    printf 'cauer 1\nbondgraph g domain translational {\n Se F\n 1 v0\n bond F -> v0\n'
    for k in $(seq 1 300); do printf ' I m%d = %d\n R r%d = 1\n 0 c%d\n C k%d = 1\n 1 v%d\n bond v%d -> m%d ; bond v%d -> r%d ; bond v%d -> c%d ; bond c%d -> k%d ; bond c%d -> v%d\n' $k $k $k $k $k $k $((k - 1)) $k $((k - 1)) $k $((k - 1)) $k $k $k $k $k; done
    printf '}\nderive state of g\n'
} | bg bigstate
run 4 "state of 1200 elements" state "$W/bigstate.bg"
run 4 "check state of 1200 elements" check "$W/bigstate.bg"

# ---- 5. Diagnostics that scale ---------------------------------------------------------------
{
    printf 'cauer 1\nbondgraph g domain translational {\n'
    for k in $(seq 1 20000); do printf '  bond a%d -> b%d\n' $k $k; done
    printf '}\n'
} | bg dangling
run 5 "check 20000 dangling bonds" check "$W/dangling.bg"
run 5 "run 20000 dangling bonds" run "$W/dangling.bg"
run 5 "state 20000 dangling bonds" state "$W/dangling.bg"
printf 'cauer 1\n%s\n' "$(rep 20000 'param p = ) ;' ' ')" | bg longline
run 5 "check one line of 20000 errors" check "$W/longline.bg"
printf 'cauer 1\nparam a = %s\n' "$(rep 200000 x '')" | bg longname
run 5 "check 200000-character unknown name" check "$W/longname.bg"
{
    printf 'cauer 1\n'
    for k in $(seq 1 20000); do printf 'param p%d = q%d\n' $k $k; done
} | bg unknowns
run 5 "check 20000 unknown names" check "$W/unknowns.bg"
run 5 "check --json 20000 unknown names" check --json "$W/unknowns.bg"
{
    printf 'cauer 1\n'
    for k in $(seq 1 20000); do printf 'param p = %d\n' $k; done
} | bg duplicates
run 5 "check 20000 duplicate names" check "$W/duplicates.bg"
run 5 "tf error in a 120000-character expression" tf "$(rep 60000 s +)+)"

# ---- 6. Wrong results printed as right -------------------------------------------------------
zero() {
    printf 'cauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n %s\n R r = 1\n C k = 1\n bond F -> v ; bond v -> x ; bond v -> r ; bond v -> k\n}\nderive state of g\n' "$2" | bg "zero_$1"
    run 6 "state with \`$2\`" state "$W/zero_$1.bg"
}
zero a "I x = 0"
zero b "C x = 0"
zero c "I x = s"
zero d "R x = 1/s"
zero e "I x = -2"
zero f "I x = 1e400"
zero g "C x = 1e-400"
run 6 "tf 1/s^2 --at 0" tf "1/s^2" --at 0
run 6 "tf (s+1)/(s+2) --at 1e300" tf "(s+1)/(s+2)" --at 1e300
run 6 "tf (s+1)/(s+2) --at -1e300" tf "(s+1)/(s+2)" --at -1e300
run 6 "tf 1e300*s^2 --at 1e200" tf "1e300*s^2" --at 1e200
run 6 "tf 1e-300/s^3 --at 1e-200" tf "1e-300/s^3" --at 1e-200
run 6 "tf --at=-nan" tf "s" --at=-nan
run 6 "tf 1e300*s+1e-300 (poles/zeros)" tf "(1e300*s+1)/(1e-300*s+1)"
run 6 "tf (s+1)^30 multiplicity" tf "1/(s+1)^30"
run 6 "tf (s^2+1)^5 multiplicity" tf "1/(s^2+1)^5"
run 6 "realize --kt 1e400" realize "(s+1)/(s+2)" --kt 1e400
run 6 "realize --kt 1e200" realize "(s+1)/(s+2)" --kt 1e200
run 6 "realize --kt 0" realize "(s+1)/(s+2)" --kt 0
run 6 "realize --kt nan" realize "(s+1)/(s+2)" --kt nan
run 6 "realize --kt=-3" realize "(s+1)/(s+2)" --kt=-3
run 6 "realize 1e300*(s+1)/(s+2) spice" realize "1e300*(s+1)/(s+2)" --format spice
run 6 "realize 1e-300*(s+1)/(s+2) spice" realize "1e-300*(s+1)/(s+2)" --format spice
run 6 "realize --num 1e400" realize --num 1e400,1 --den 1,2
run 6 "realize --num nan" realize --num nan,1 --den 1,2
run 6 "realize not positive real" realize "(s-1)/(s+2)"
FORBID="marginally stable|j on the imaginary axis" run 6 "reduce 1/((s+1e-8)*(s+1e8))" reduce "1/((s+1e-8)*(s+1e8))" --order 1
run 6 "reduce 1/((s+1)*(s+1e12)) --order 1" reduce "1/((s+1)*(s+1e12))" --order 1
run 6 "reduce 1/(s*(s+1)) --order 1" reduce "1/(s*(s+1))" --order 1
run 6 "reduce 1/((s-1)*(s+2)) --order 1" reduce "1/((s-1)*(s+2))" --order 1
run 6 "reduce --tol nan" reduce "1/((s+1)*(s+2))" --tol nan
run 6 "passivity 1e300*s/(s+1e-300)" passivity "1e300*s/(s+1e-300)"
run 6 "pfe 1/((s+1)^3*(s+1e-12))" pfe "1/((s+1)^3*(s+1e-12))"
run 6 "twoport series(1/s) --at 0" twoport "series(1/s)" --at 0
run 6 "twoport series(s) --at nan" twoport "series(s)" --at nan
run 6 "twoport shunt(1/(s-s))" twoport "shunt(1/(s-s))"
run 6 "synthesize unknown in a dead chain" synthesize "series(X)" "shunt(0)" --form z --entry 11 --desired "s+1"
printf 'cauer 1\nparam C = 1e-300 F\nparam G = 1 S\nchain c domain electrical {\n series 1/(C*s)\n shunt G\n}\n' | bg tm_at
run 6 "tmatrix --at 1e300" tmatrix "$W/tm_at.bg" --at 1e300
run 6 "tmatrix --at nan" tmatrix "$W/tm_at.bg" --at nan
printf 'cauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n I m = 1\n bond F -> v ; bond v -> m\n}\nbondgraph h domain electrical {\n Se U\n 1 i\n R r = 1\n bond U -> i ; bond i -> r\n}\nchain c domain translational {\n series 1/(C2*s)\n}\nparam C2 = 1 F\n' | bg units
run 6 "check admittance where an impedance belongs" check "$W/units.bg"
awk 'BEGIN{print "w,re,im"; for(i=0;i<40;i++){w=0.1*exp(i*0.1); printf "%.17g,nan,%.17g\n", w, -w}}' >"$W/nan.csv"
run 6 "fit data with NaN" fit "$W/nan.csv" --order 2
awk 'BEGIN{print "w,re,im"; for(i=0;i<40;i++){w=0.1*exp(i*0.1); printf "%.17g,1e308,1e308\n", w}}' >"$W/huge.csv"
run 6 "fit data of 1e308" fit "$W/huge.csv" --order 2
awk 'BEGIN{print "w,re,im"; for(i=0;i<40;i++){printf "1,1,0\n"}}' >"$W/same.csv"
run 6 "fit 40 samples at one frequency" fit "$W/same.csv" --order 2
awk 'BEGIN{print "w,re,im"; for(i=0;i<40;i++){w=-1-i; printf "%.17g,1,0\n", w}}' >"$W/neg.csv"
run 6 "fit negative frequencies" fit "$W/neg.csv" --order 2

# ---- 7. Limits of parameters -----------------------------------------------------------------
printf 'cauer 1\nparam K -> inf\nparam Z = (K*s+1)/(K+s)\ncheck passivity Z\nexpand Z\nrealize Z as N\n' | bg limit_inf
run 7 "run K -> inf in passivity, expand, realize" run "$W/limit_inf.bg"
printf 'cauer 1\nparam K -> 0\nparam Z = (K*s+1)/(K+s)\ncheck passivity Z\n' | bg limit_zero
run 7 "run K -> 0 (diverges)" run "$W/limit_zero.bg"
printf 'cauer 1\nparam K -> inf\nparam Z = K*s + 1\ncheck passivity Z\n' | bg limit_div
run 7 "run K -> inf that diverges" run "$W/limit_div.bg"
printf 'cauer 1\nparam K -> inf\nparam J -> inf\nparam Z = (K*J*s+1)/(K*J+K+s)\nreduce Z to order 1\n' | bg limit_two
run 7 "run two limits" run "$W/limit_two.bg"
printf 'cauer 1\nparam K -> inf N*m/rad\nchain c domain rotational {\n shunt unknown Ya\n shunt s/K\n series 1 + s\n}\nsynthesize Ya in c such that effort(port1)/flow(port1) = gain(k = 2)\n' | bg limit_chain
run 7 "run limit inside a chain" run "$W/limit_chain.bg"

# ---- 8. Errors with a location ---------------------------------------------------------------
plantarg() {
    printf 'cauer 1\nplant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = %s)\nparam kh = stern.stiffness\nparam Z = kh/s + 1\ncheck passivity Z\n' "$2" | bg "plant_$1"
    run 8 "check plant speed = $2" check "$W/plant_$1.bg"
    run 8 "run plant speed = $2" run "$W/plant_$1.bg"
}
plantarg a 0
plantarg b -8
plantarg c 1e400
plantarg d "1/0"
plantarg e "s"
run 8 "simulate --speed 0" simulate full-sweep --speed 0
run 8 "simulate --speed=-1" simulate emergency-surfacing --speed=-1
run 8 "simulate --speed nan" simulate full-sweep --speed nan
run 8 "simulate --depth inf" simulate emergency-surfacing --depth inf
run 8 "simulate --blow 1e300" simulate emergency-surfacing --blow 1e300
run 8 "simulate sea-state --duration=-5" simulate sea-state --duration=-5

# ---- 9. --out safety -------------------------------------------------------------------------
printf 'cauer 1\nmodel m\nparam Z = (s+1)/(s+2)\ncheck passivity Z\nplot bode Z\n' | bg out_model
mkdir -p "$W/out_link"
echo "outside" >"$W/outside.txt"
ln -s ../outside.txt "$W/out_link/report.md"
run 9 "run --out with report.md -> ../outside" run "$W/out_model.bg" --out "$W/out_link" -q
if [ "$(cat "$W/outside.txt")" != "outside" ]; then echo "9  | BAD: the file outside the folder was overwritten"; bad=$((bad + 1)); fi
mkdir -p "$W/out_dirlink"
ln -s "$W" "$W/out_dirlink/figures"
run 9 "run --out with a symlinked subfolder" run "$W/out_model.bg" --out "$W/out_dirlink" -q
mkdir -p "$W/out_ro"
touch "$W/out_ro/results.json"
chmod a-w "$W/out_ro/results.json"
run 9 "run --out with a read-only results.json" run "$W/out_model.bg" --out "$W/out_ro" -q
printf 'cauer 1\nmodel m\nparam Z = (s+1)/(s+2)\nrealize Z as %s\n' "$(rep 300 N '')" | bg out_long
run 9 "run --out with a 300-character result name" run "$W/out_long.bg" --out "$W/out_long_dir" -q
touch "$W/out_file"
run 9 "run --out that is a file" run "$W/out_model.bg" --out "$W/out_file" -q
mkdir -p "$W/sim_link"
ln -s ../outside.txt "$W/sim_link/full_sweep.svg"
run 9 "simulate --out with a symlinked figure" simulate full-sweep --out "$W/sim_link"
if [ "$(cat "$W/outside.txt")" != "outside" ]; then echo "9  | BAD: simulate overwrote the file outside the folder"; bad=$((bad + 1)); fi

# ---- 10. A closed stdout ---------------------------------------------------------------------
run 10 "tf (s+1)^300 | head -c 1" --pipe tf "(s+1)^300"
run 10 "tf --json | head -c 1" --pipe tf "(s+1)^300" --json
run 10 "pfe | head -c 1" --pipe pfe "1/((s+1)^9*(s+2)^9)"
run 10 "passivity | head -c 1" --pipe passivity "(s^2+s+1)/(s^2+s+4)"
run 10 "realize | head -c 1" --pipe realize "(s^2+s+1)/(s^2+s+4)"
run 10 "realize spice | head -c 1" --pipe realize "(s^2+s+1)/(s^2+s+4)" --format spice
run 10 "reduce | head -c 1" --pipe reduce "1/((s+1)*(s+2)*(s+3))" --order 1
run 10 "synthesize | head -c 1" --pipe synthesize
run 10 "simulate full-sweep | head -c 1" --pipe simulate full-sweep
run 10 "simulate --json | head -c 1" --pipe simulate sea-state --json
run 10 "check --json | head -c 1" --pipe check --json "$W/unknowns.bg"
run 10 "run | head -c 1" --pipe run "$W/out_model.bg"
run 10 "run --json | head -c 1" --pipe run "$W/out_model.bg" --json
run 10 "tmatrix | head -c 1" --pipe tmatrix "$W/long_chain.bg"
run 10 "state | head -c 1" --pipe state "$W/bigstate.bg"
run 10 "fit | head -c 1" --pipe fit "$W/small.csv" --order 2
run 10 "twoport | head -c 1" --pipe twoport "series(s)" "shunt(1/s)"

# ---- 11. Byte-order marks and line ends ------------------------------------------------------
printf '\xef\xbb\xbfcauer 1\r\nparam Z = (s+1)/(s+2)\r\ncheck passivity Z\r\n' >"$W/bom.bg"
run 11 "check BOM + CRLF" check "$W/bom.bg"
run 11 "run BOM + CRLF" run "$W/bom.bg"
printf '\xef\xbb\xbfcauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n I m = 1\n bond F -> v ; bond v -> m\n}\n' >"$W/bom_state.bg"
run 11 "state BOM" state "$W/bom_state.bg"
printf '\xef\xbb\xbfcauer 1\nparam L = 1 H\nparam G = 1 S\nchain c domain electrical {\n series L*s\n shunt G\n}\n' >"$W/bom_chain.bg"
run 11 "tmatrix BOM" tmatrix "$W/bom_chain.bg"
printf '\xef\xbb\xbf' >"$W/bom.csv"
cat "$W/small.csv" >>"$W/bom.csv"
run 11 "fit CSV with BOM" fit "$W/bom.csv" --order 2
printf '\xef\xbb\xbf\xef\xbb\xbfcauer 1\n' >"$W/bom2.bg"
run 11 "check two BOMs" check "$W/bom2.bg"
run 11 "tf with a BOM" tf "$(printf '\xef\xbb\xbfs+1')"
printf '\xef\xbb\xbf{"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0]]}' >"$W/bom_ss.json"
printf '{"A": [[-1e308, 1e308], [0, -1]], "B": [[1e308], [1]], "C": [[1e308, 1]], "D": [[0]]}' >"$W/huge_ss.json"
run 11 "reduce --ss JSON with BOM" reduce --ss "$W/bom_ss.json" --order 1

# ---- 12. Exit statuses -----------------------------------------------------------------------
run 12 "passivity positive real (0)" passivity "(s+1)/(s+2)"
run 12 "passivity not positive real (1)" passivity "(s-1)/(s+2)"
run 12 "passivity --matrix not PR (1)" passivity --matrix "1" "2" "2" "1"
run 12 "passivity error (2)" passivity "1/(s-s)"
run 12 "passivity --json not PR (1)" passivity --json "s^3"
printf 'cauer 1\nparam Z = (s-1)/(s+2)\ncheck passivity Z\n' | bg notpr
run 12 "run with a not-PR verdict" run "$W/notpr.bg"
run 12 "check missing file (2?)" check "$W/does_not_exist.bg"
run 12 "tf bad usage" tf
run 12 "fit missing file" fit "$W/does_not_exist.csv"

# ---- Second pass: new inputs of every family -------------------------------------------------
# 1. Depth: long chains of parameters, nested sums, deep calls.
{
    printf 'cauer 1\nparam p0 = s + 1\n'
    for k in $(seq 1 5000); do printf 'param p%d = p%d + 1\n' $k $((k - 1)); done
    printf 'param Z = 1/p5000\ncheck passivity Z\n'
} | bg param_chain
run 1 "check 5000 chained parameters" check "$W/param_chain.bg"
run 1 "run 5000 chained parameters" run "$W/param_chain.bg"
run 1 "tf 5000 nested sums (s+(s+(...)))" tf "$(rep 5000 '(s+' '')1$(rep 5000 ')' '')"
run 1 "tf 3000 nested quotients" tf "$(rep 3000 '1/(1+' '')s$(rep 3000 ')' '')"
printf 'cauer 1\nparam a = %ss\n' "$(rep 50000 - '')" | bg deep_neg
run 1 "check 50000 unary minus" check "$W/deep_neg.bg"
run 1 "tf 10000 powers ^1 chained" tf "$(rep 10000 '(' '')s$(rep 10000 ')^1' '')"
run 1 "twoport 5000-deep parentheses" twoport "series($(rep 5000 '(' '')s$(rep 5000 ')' ''))"

# 2. Plots: extreme ranges and points.
printf 'cauer 1\nparam Z = (s+1)/(s+2)\nplot bode Z from 1e-300 to 1e300\n' | bg plot_range
run 2 "run plot bode from 1e-300 to 1e300" run "$W/plot_range.bg" --out "$W/plot_range_out" -q
printf 'cauer 1\nparam Z = (s+1)/(s+2)\nplot bode Z from 1e-320 to 1e-310\n' | bg plot_denormal
run 2 "run plot bode over denormals" run "$W/plot_denormal.bg" --out "$W/plot_denormal_out" -q
printf 'cauer 1\nparam Z = (s+1)/(s+2)\nplot bode Z points 100001\n' | bg plot_points
run 2 "check plot points 100001" check "$W/plot_points.bg"
printf 'cauer 1\nparam Z = 1/(s^2+1e-300*s+1)\nplot step Z to 1000000\n' | bg plot_step_long
run 2 "run step of a lossless-ish pole to 1e6 s" run "$W/plot_step_long.bg" --out "$W/plot_step_long_out" -q
printf 'cauer 1\nparam Z = 1e-300*(s+1)/(s+2)\nplot nyquist Z\n' | bg plot_tiny
run 2 "run nyquist of 1e-300 (s+1)/(s+2)" run "$W/plot_tiny.bg" --out "$W/plot_tiny_out" -q
printf 'cauer 1\nparam Z = s^900/(s+1)^900\nplot bode Z\n' | bg plot_900
run 2 "run bode of s^900/(s+1)^900" run "$W/plot_900.bg" --out "$W/plot_900_out" -q

# 3. Sizes after nesting and inlining.
run 3 "tf ((s^2+1)^30)^30" tf "((s^2+1)^30)^30"
run 3 "tf (s^500)*(s^500)*s" tf "(s^500)*(s^500)*s"
run 3 "tf 1/(1/(s^999))^2" tf "1/(1/(s^999))^2"
{
    printf 'cauer 1\nparam p0 = s + 1\n'
    for k in $(seq 1 12); do printf 'param p%d = p%d^2\n' $k $((k - 1)); done
} | bg squaring
run 3 "check 12 squarings (degree 4096)" check "$W/squaring.bg"
printf 'cauer 1\nparam a\nparam b\nparam Z = ((a*s+b)^40)^40\n' | bg sym_nest
run 3 "check ((a s + b)^40)^40 in parameters" check "$W/sym_nest.bg"
br() {
    printf 'cauer 1\n%smodel m\nchain c domain rotational {\n shunt unknown Ya\n series 1 + s\n}\nsynthesize Ya in c such that effort(port1)/flow(port1) = bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = %s)\n' "$3" "$2" | bg "br_$1"
    run 3 "check bandreject n = $2 $3" check "$W/br_$1.bg"
}
br a 0 ""
br b 2.5 ""
br c -3 ""
br d 51 ""
br e N 'param N = 1e6\n'
br f 1e99 ""
run 3 "simulate full-sweep --hold 1e300" simulate full-sweep --hold 1e300
run 3 "simulate full-sweep --hold 1e6" simulate full-sweep --hold 1e6
run 3 "simulate full-sweep --hold inf" simulate full-sweep --hold inf
run 3 "simulate full-sweep --sample-interval 1e-300" simulate full-sweep --sample-interval 1e-300
run 3 "simulate sea-state --components 100000 --duration 600" simulate sea-state --components 100000
run 3 "simulate sea-state --sample-interval 1e-300" simulate sea-state --sample-interval 1e-300
run 3 "twoport series((s+1)^999) twice" twoport "series((s+1)^999)" "series((s+1)^999)"
run 3 "pfe 1/(s+1)^1000" pfe "1/(s+1)^1000"
run 3 "passivity (s+1)^1000/(s+2)^1000" passivity "(s+1)^1000/(s+2)^1000"

# 4. Cost on ordinary inputs of larger size.
run 4 "passivity 1/(s^30+s+1)" passivity "1/(s^30+s+1)"
run 4 "pfe 1/(s^60+1)" pfe "1/(s^60+1)"
run 4 "tf (s^2+s+1)^300" tf "(s^2+s+1)^300"
FORBID="marginally stable|j on the imaginary axis" run 4 "reduce 1/((s+1)^16*(s+2)^16)" reduce "1/((s+1)^16*(s+2)^16)" --order 2
run 4 "reduce 1/(s+1)^17 (over the multiplicity limit)" reduce "1/(s+1)^17" --order 2
run 4 "passivity product of 200 first orders" passivity "$(awk 'BEGIN{printf "("; for(k=1;k<=100;k++){if(k>1)printf "*"; printf "(s+%d)",2*k-1}; printf ")/("; for(k=1;k<=100;k++){if(k>1)printf "*"; printf "(s+%d)",2*k}; printf ")"}')"
printf 'cauer 1\nparam K = 2\nparam Z = (K*s+1)^16/(s+K)^16\ncheck passivity Z\n' | bg gcd16
run 4 "run (K s + 1)^16/(s + K)^16" run "$W/gcd16.bg"

# 5. Diagnostics of long names and long lines.
run 5 "tf 100000-character unknown function" tf "$(rep 100000 x '')(s)"
run 5 "tf 100000-character unknown name" tf "$(rep 100000 y '')+s"
printf 'cauer 1\nparam a = s\r\n%s\r\n' "$(rep 5000 'param b = ) ' '')" | bg crlf_errors
run 5 "check 5000 errors on a CRLF line" check "$W/crlf_errors.bg"
printf 'cauer 1\nparam Z = %s)\n' "$(rep 200000 's+' '')s" | bg long_valid_line
run 5 "check error at the end of a 400 KB line" check "$W/long_valid_line.bg"
printf 'cauer 1\nparam %s = 1\nparam b = %s\n' "$(rep 100000 q '')" "$(rep 99999 q '')" | bg near_name
run 5 "check 100000-character name, near miss" check "$W/near_name.bg"

# 6. Non-finite and wrong results.
run 6 "tf 1/(s^2+1e-300) --at 1e-160" tf "1/(s^2+1e-300)" --at 1e-160
run 6 "tf (s+1)^999/(s+2)^999 --at 1e5" tf "(s+1)^999/(s+2)^999" --at 1e5
run 6 "tf 1e-320*s" tf "1e-320*s"
run 6 "tf --at 1e400" tf "s" --at 1e400
run 6 "tf --at=-inf" tf "s" --at=-inf
run 6 "tf --at 4.9e-324" tf "1/s" --at 4.9e-324
run 6 "realize 1e300*s" realize "1e300*s"
run 6 "realize (s+1e300)/(s+1e-300)" realize "(s+1e300)/(s+1e-300)"
run 6 "realize 1e-320*s (denormal element)" realize "1e-320*s"
run 6 "realize 1e200*(s+1)/(s+2) spice" realize "1e200*(s+1)/(s+2)" --format spice
run 6 "realize --kt 1e-400" realize "(s+1)/(s+2)" --kt 1e-400
run 6 "realize --kt 1e-200" realize "(s+1)/(s+2)" --kt 1e-200
run 6 "realize --kt inf" realize "(s+1)/(s+2)" --kt inf
run 6 "realize --den 0,0" realize --num 1 --den 0,0
run 6 "twoport series(1e308*s) shunt(1e308*s) --at 1e10" twoport "series(1e308*s)" "shunt(1e308*s)" --at 1e10
run 6 "passivity 1e308*s+1e-308/s" passivity "1e308*s+1e-308/s"
run 6 "pfe 1/(s*(s+1e-300))" pfe "1/(s*(s+1e-300))"
FORBID="marginally stable|j on the imaginary axis|positive real .*: yes" run 6 "reduce 1/((s-1e-9)*(s+1e9))" reduce "1/((s-1e-9)*(s+1e9))" --order 1
FORBID="marginally stable|j on the imaginary axis" run 6 "reduce 1/(s^2+1e-20*s+1)*(s+2)" reduce "1/((s^2+1e-20*s+1)*(s+2))" --order 1
run 6 "reduce 1/(s^2+1) exactly marginal" reduce "1/((s^2+1)*(s+1))" --order 1
run 6 "reduce --ss with 1e308 entries" reduce --ss "$W/huge_ss.json" --order 1
run 6 "simulate sea-state --hs 1e300" simulate sea-state --hs 1e300
run 6 "simulate sea-state --za 1,1e308/1,1" simulate sea-state --za "1,1e308/1,1" --duration 60
awk 'BEGIN{print "w,re,im"; for(i=0;i<40;i++){w=0.1*exp(i*0.1); printf "%.17g,inf,%.17g\n", w, -w}}' >"$W/inf.csv"
run 6 "fit data with inf" fit "$W/inf.csv" --order 2
printf 'cauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n I m = 1e308\n C k = 1e-308\n R r = 1e308\n bond F -> v ; bond v -> m ; bond v -> k ; bond v -> r\n}\nderive state of g\n' | bg huge_elems
run 6 "state with elements 1e308 and 1e-308" state "$W/huge_elems.bg"
printf 'cauer 1\nmodel m\nparam Z = 1e300*(s+1)/(s+2)\nrealize Z as N\n' | bg realize_huge
run 6 "run realize 1e300 (s+1)/(s+2)" run "$W/realize_huge.bg"

# 7. Limits of parameters in every step that takes a function.
printf 'cauer 1\nparam K -> inf\nparam Z = (K*s+1)/(K+s)/(s+2)\nreduce Z to order 1\nplot bode Z\npfe Z\n' | bg limit_steps
run 7 "run K -> inf in reduce, plot, pfe" run "$W/limit_steps.bg" --out "$W/limit_steps_out" -q
printf 'cauer 1\nparam K -> 0\nparam Z = (K*s+1)/(s+1)\nrealize Z as N\n' | bg limit_zero2
run 7 "run K -> 0 in realize" run "$W/limit_zero2.bg"
printf 'cauer 1\nparam K -> inf\nparam J = K^2\nparam Z = (J*s+1)/(J+s)\ncheck passivity Z\n' | bg limit_derived
run 7 "run a parameter derived from a limit" run "$W/limit_derived.bg"

# 8. Located errors.
printf 'cauer 1\nplant stern = hydro.control_surface(rho = 1010, area = 0, height = 2.5, arm = 0.15, speed = 8)\nparam kh = stern.stiffness\nparam Z = kh/s + 1\ncheck passivity Z\n' | bg plant_area
run 8 "check plant area = 0" check "$W/plant_area.bg"
printf 'cauer 1\nmodel m\nchain c domain rotational {\n shunt unknown Ya\n series 1 + s\n}\nsynthesize Ya in c such that effort(port1)/flow(port1) = bandreject(tau1 = -1, tau2 = 5, alpha = 6, n = 2)\n' | bg br_neg
run 8 "run bandreject tau1 = -1" run "$W/br_neg.bg"
printf 'cauer 1\nsimulate no_such_scenario\n' | bg sim_unknown
run 8 "check simulate of an unknown scenario" check "$W/sim_unknown.bg"
printf 'cauer 1\nparam Z = s^2/(s+1)\nrealize Z as N\n' | bg realize_improper
run 8 "run realize of a non-PR function" run "$W/realize_improper.bg"

# 9. --out into folders with links.
mkdir -p "$W/out_tmp_link"
ln -s ../outside.txt "$W/out_tmp_link/.report.md.tmp"
run 9 "run --out with a planted .report.md.tmp link" run "$W/out_model.bg" --out "$W/out_tmp_link" -q
if [ "$(cat "$W/outside.txt")" != "outside" ]; then echo "9  | BAD: a planted temporary link was followed"; bad=$((bad + 1)); fi
mkdir -p "$W/fit_link"
ln -s ../outside.txt "$W/fit_link/fit.svg"
run 9 "fit --out with fit.svg -> ../outside" fit "$W/small.csv" --order 2 --out "$W/fit_link"
if [ "$(cat "$W/outside.txt")" != "outside" ]; then echo "9  | BAD: fit overwrote the file outside the folder"; bad=$((bad + 1)); fi
mkdir -p "$W/sim_link2"
ln -s ../outside.txt "$W/sim_link2/full-sweep.svg"
run 9 "simulate --out with full-sweep.svg -> ../outside" simulate full-sweep --out "$W/sim_link2"
if [ "$(cat "$W/outside.txt")" != "outside" ]; then echo "9  | BAD: simulate overwrote the file outside the folder"; bad=$((bad + 1)); fi
ln -s outside.txt "$W/draw_link.svg"
run 9 "draw --out onto a symlink" draw "$W/bom_state.bg" --out "$W/draw_link.svg"
if [ "$(cat "$W/outside.txt")" != "outside" ]; then echo "9  | BAD: draw followed a link"; bad=$((bad + 1)); fi
ln -s "$W/nowhere" "$W/out_dangling"
run 9 "run --out that is a dangling link" run "$W/out_model.bg" --out "$W/out_dangling" -q
printf 'cauer 1\nmodel m\nparam Z = (s+1)/(s+2)\nrealize Z as %s\n' "$(rep 150 'é' '')" | bg out_unicode
run 9 "run --out with a 300-byte Unicode result name" run "$W/out_unicode.bg" --out "$W/out_unicode_dir" -q

# 10. A closed stdout, for every subcommand.
run 10 "check | head -c 1" --pipe check "$W/out_model.bg"
run 10 "draw | head -c 1" --pipe draw "$W/bom_state.bg"
run 10 "draw --format tikz | head -c 1" --pipe draw "$W/bom_state.bg" --format tikz
run 10 "simulate emergency-surfacing | head -c 1" --pipe simulate emergency-surfacing
run 10 "simulate sea-state | head -c 1" --pipe simulate sea-state --duration 60
run 10 "pfe --json | head -c 1" --pipe pfe "1/((s+1)^9*(s+2)^9)" --json
run 10 "passivity not PR | head -c 1" --pipe passivity "(s-1)/(s+2)"
run 10 "reduce --json | head -c 1" --pipe reduce "1/((s+1)*(s+2)*(s+3))" --order 1 --json
run 10 "fit --json | head -c 1" --pipe fit "$W/small.csv" --order 2 --json
run 10 "state --json | head -c 1" --pipe state "$W/bom_state.bg" --json
run 10 "tmatrix --json | head -c 1" --pipe tmatrix "$W/bom_chain.bg" --json
run 10 "twoport --json | head -c 1" --pipe twoport "series(s)" --json
run 10 "--help | head -c 1" --pipe --help
run 10 "tf --help | head -c 1" --pipe tf --help
run 10 "--version | head -c 1" --pipe --version

# 11. Byte-order marks and line ends.
printf 'cauer 1\r\nparam Z = (s+1)/(s+2)\r\ncheck passivity Z\r\n' >"$W/crlf.bg"
run 11 "run CRLF only" run "$W/crlf.bg"
printf 'cauer 1\rparam Z = (s+1)/(s+2)\rcheck passivity Z\r' >"$W/cr.bg"
run 11 "check CR-only line ends" check "$W/cr.bg"
printf 'cauer 1\nparam Z = (s+1)/(s+2)\n\xef\xbb\xbfcheck passivity Z\n' >"$W/bom_mid.bg"
run 11 "check a BOM in the middle" check "$W/bom_mid.bg"
printf '\xff\xfec\x00a\x00u\x00e\x00r\x00 \x001\x00\n\x00' >"$W/utf16.bg"
run 11 "check UTF-16 file" check "$W/utf16.bg"
printf '\xef\xbb\xbfw,re,im\r\n' >"$W/bom_crlf.csv"
awk 'BEGIN{for(i=0;i<50;i++){w=0.1*exp(i*0.1); printf "%.17g,%.17g,%.17g\r\n", w, 1/(1+w*w), -w/(1+w*w)}}' >>"$W/bom_crlf.csv"
run 11 "fit CSV with BOM and CRLF" fit "$W/bom_crlf.csv" --order 1
printf '\xef\xbb\xbfcauer 1\r\nbondgraph g domain translational {\r\n Se F\r\n 1 v\r\n I m = 1\r\n bond F -> v ; bond v -> m\r\n}\r\n' >"$W/bom_crlf_draw.bg"
run 11 "draw BOM + CRLF" draw "$W/bom_crlf_draw.bg"

# 12. Exit statuses of passivity.
run 12 "passivity lossless (s^2+1)/s (0)" passivity "(s^2+1)/s"
run 12 "passivity -1 (1)" passivity "-1"
run 12 "passivity empty (2)" passivity ""
run 12 "passivity --json error (2)" passivity --json "1/(s-s)"
run 12 "passivity --matrix PR (0)" passivity --matrix "2" "1" "1" "2"
run 12 "passivity not PR | head (1)" --pipe passivity "s^3"
run 12 "passivity unknown name (2)" passivity "x+s"

echo
echo "inputs: $total, bad: $bad"
echo "worst time: $worst_time s ($worst_time_case)"
echo "worst memory: $worst_mem MB ($worst_mem_case)"
[ $bad = 0 ]
