rampart_add_test(synth_tests
  SOURCES parse_test.cpp limits_test.cpp synthesis_test.cpp conformance_test.cpp partition_test.cpp
  DEPS rampart::synth nlohmann_json::nlohmann_json
  LABELS synth)
# the conformance test compares BDDs through the internal encoder
target_link_libraries(synth_tests PRIVATE BuDDy::BuDDy)

# rampart synth: the verdict is the first line, exit 0 for both verdicts, 2 for bad input, no partial output
set(cli $<TARGET_FILE:rampart_cli>)
set(specs ${PROJECT_SOURCE_DIR}/tests/data)
set(out ${CMAKE_BINARY_DIR}/test-tmp/synth_cli)
add_test(NAME synth_cli_realizable_writes_strategies
  COMMAND sh -c "set -e; rm -rf '${out}'; mkdir -p '${out}'
    '${cli}' synth '${specs}/synth/counter.structuredslugs' --strategy '${out}/s.aut' --check > '${out}/a.txt'
    test \"$(head -1 '${out}/a.txt')\" = realizable
    grep -q '^State 0 with rank 0 -> <target@0.0.4:0' '${out}/s.aut'
    grep -q 'With successors : ' '${out}/s.aut'
    '${cli}' synth '${specs}/synth/counter.structuredslugs' --strategy '${out}/s.json' --semantics robotics > /dev/null
    python3 -c \"import json,sys; d=json.load(open('${out}/s.json')); sys.exit(0 if d['nodes'] else 1)\"
    '${cli}' synth '${specs}/synth/counter.structuredslugs' --strategy '${out}/s.dot' > /dev/null
    grep -q 'digraph strategy' '${out}/s.dot'")
add_test(NAME synth_cli_unrealizable_explains
  COMMAND sh -c "set -e; rm -rf '${out}u'; mkdir -p '${out}u'
    '${cli}' synth '${specs}/synth/conflict.structuredslugs' --explain --counterstrategy '${out}u/c.json' > '${out}u/a.txt'
    test \"$(head -1 '${out}u/a.txt')\" = unrealizable
    grep -q 'req -> next(grant)' '${out}u/a.txt'
    grep -q 'system_stuck' '${out}u/c.json'
    '${cli}' synth '${specs}/slugs/specs/unrealizable1.slugsin' --json > '${out}u/j.txt'
    test \"$(head -1 '${out}u/j.txt')\" = unrealizable
    tail -1 '${out}u/j.txt' | python3 -c \"import json,sys; d=json.load(sys.stdin); sys.exit(0 if d['realizable'] is False else 1)\"")
add_test(NAME synth_cli_bad_input_exits_2
  COMMAND sh -c "rm -rf '${out}b'; mkdir -p '${out}b'; printf '[INPUT]\\nx: 0...3\\n[ENV_INIT]\\nx = 9\\n' > '${out}b/bad.structuredslugs'
    '${cli}' synth '${out}b/bad.structuredslugs' --strategy '${out}b/s.json' 2> '${out}b/err.txt'; rc=$?
    test $rc -eq 2 || exit 1
    grep -q 'bad.structuredslugs:4:5: 9 is out of the range 0...3' '${out}b/err.txt' || exit 1
    test ! -e '${out}b/s.json' || exit 1
    '${cli}' synth '${out}b/missing.slugsin'; test $? -eq 2 || exit 1
    '${cli}' synth '${specs}/synth/counter.structuredslugs' --strategy '${out}b/s.txt'; test $? -eq 2 || exit 1
    test ! -e '${out}b/s.txt'")
set_tests_properties(synth_cli_realizable_writes_strategies synth_cli_unrealizable_explains
  synth_cli_bad_input_exits_2 PROPERTIES LABELS "synth;cli")

# rampart-synth: the same command as a program of its own, and it loads none of the other modules
set(synth_cli $<TARGET_FILE:rampart_synth_cli>)
add_test(NAME synth_cli_standalone_program
  COMMAND sh -c "set -e; rm -rf '${out}p'; mkdir -p '${out}p'
    '${synth_cli}' -q '${specs}/synth/counter.structuredslugs' --strategy '${out}p/s.aut' --check > '${out}p/a.txt'
    test \"$(head -1 '${out}p/a.txt')\" = realizable
    grep -q 'With successors : ' '${out}p/s.aut'
    '${synth_cli}' '${specs}/slugs/specs/unrealizable1.slugsin' > '${out}p/u.txt'
    test \"$(head -1 '${out}p/u.txt')\" = unrealizable
    rc=0; '${synth_cli}' '${out}p/missing.slugsin' 2> '${out}p/err.txt' || rc=$?
    test $rc -eq 2
    grep -q 'missing.slugsin: no such file' '${out}p/err.txt'
    ! readelf -d '${synth_cli}' | grep -q -E 'libpcl|liboctomap|libapriltag'")
set_tests_properties(synth_cli_standalone_program PROPERTIES LABELS "synth;cli")

# --max-memory: a game that does not fit stops with exit 1, the reason on stderr, and nothing written
add_test(NAME synth_cli_memory_limit_exits_1
  COMMAND sh -c "rm -rf '${out}m'; mkdir -p '${out}m'
    '${synth_cli}' -q --max-memory 16 '${specs}/slugs/specs/moving_obstacle_16x16_4glitches.slugsin' --counterstrategy '${out}m/c.json' 2> '${out}m/err.txt'; rc=$?
    test $rc -eq 1 || exit 1
    grep -q 'memory limit of 16 MiB' '${out}m/err.txt' || exit 1
    test ! -e '${out}m/c.json' || exit 1
    '${synth_cli}' -q --max-memory 200 '${specs}/synth/counter.structuredslugs' --check > '${out}m/a.txt' || exit 1
    test \"$(head -1 '${out}m/a.txt')\" = realizable")
set_tests_properties(synth_cli_memory_limit_exits_1 PROPERTIES LABELS "synth;cli")
