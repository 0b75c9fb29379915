"""Korean: the grader's report (lab.grading.report, plugin, grader, source, gradescope)."""

MESSAGES = {
    # -- lab.grading.report: 제출물 하나의 채점 결과, results.json, 성적표
    "report.empty_array": "(크기가 {shape}인 빈 배열)",
    "report.array_span": ", 값은 {low}부터 {high}까지",
    "report.array": "(크기가 {shape}인 배열{span})",
    "report.dropped_more": "  (그 밖에 {count}개)",
    "report.dropped_head": "채점기가 실행하지 않은 부분 (import, 정의, 상수만 채점에 "
                           "쓰입니다):",
    "report.excluded_head": "채점에서 제외한 import (자가 점검용 import는 채점에서 "
                            "제외됩니다. 채점 환경에는 표준 라이브러리와 numpy만 있습니다):",
    "report.functions_more": " 외 {count}개",
    "report.broken_file": "파일이 Python 코드로 파싱되지 않아 아무것도 채점하지 못했습니다: "
                          "{error}",
    "report.unit_file": "파일",
    "report.unit_cell": "이 셀",
    "report.broken_one": "Python 코드로 파싱되지 않는 셀이 하나 있습니다. 채점기는 이런 셀을 "
                         "통째로 건너뛰므로 그 안의 것은 하나도 채점되지 않습니다 (셀 번호는 "
                         "마크다운 셀을 포함해 노트북 맨 위부터 셉니다):",
    "report.broken_many": "Python 코드로 파싱되지 않는 셀이 {count}개 있습니다. 채점기는 이런 "
                          "셀을 통째로 건너뛰므로 그 안의 것은 하나도 채점되지 않습니다 (셀 "
                          "번호는 마크다운 셀을 포함해 노트북 맨 위부터 셉니다):",
    "report.broken_cell": "  {where} (첫 줄 {first}): {error}",
    "report.broken_missing": "    그래서 제출물에 {functions}이(가) 없는 것으로 처리됩니다: "
                             "{unit}부터 고치세요",
    "report.cause": "{name}()은(는) 파싱되지 않는 {where}에 있습니다 (이 피드백의 맨 위를 "
                    "보세요).",
    "report.graded": "채점 범위: {selection}",
    "report.not_finished": "채점을 끝내지 못했습니다: {error}",
    "report.grading": "{name} 채점 결과",
    "report.hidden": " (비공개)",
    "report.exercise": "연습 {n}  ({got}/{top})",
    "report.hidden_note": "(비공개 검사: 자세한 내용은 성적이 공개된 뒤에 보입니다)",
    "report.total": "총점: {score}/{top}",
    "report.full_marks": "  — 만점",
    "report.sandbox": "샌드박스: {summary}",
    "report.not_isolated": "참고: 이번 실행은 격리되지 않았으므로 자가 점검일 뿐 공식 성적이 "
                           "아닙니다 (자세히: grade --check-isolation).",
    "report.graded_file": "채점한 파일: {name}",
    "report.score": "점수: {score}/{top}",
    "report.test_name": "연습 {n}: {name}",
    "report.passed": "통과.",
    "report.status_error": "오류",
    "report.status_full": "만점",
    "report.status_partial": "부분 점수",
    "report.note_broken_one": "{where}이(가) 파싱되지 않음",
    "report.note_broken_many": "{where}이(가) 파싱되지 않음",
    "report.note_dropped": "제외된 문장 {count}개",
    "report.class_head": "제출물 {count}개를 {seconds}초 동안 채점했습니다 (동시 작업 {jobs}개)",
    "report.class_points": ": 평균 {mean}/{top}, 중앙값 {median}, 만점 {full}명",
    "report.class_errors": ", 채점하지 못한 제출물 {count}개",
    "report.note_flagged": "다른 연습의 파일 (flag 열 참고)",
    "report.class_flagged": ", 다른 연습의 파일로 표시된 제출물 {count}개",
    "report.class_similar": ", 다른 코드와 비슷하다고 표시된 제출물 {count}개 (similarity 열; "
                            "--similarity-report로 두 코드를 나란히 볼 수 있습니다)",
    "report.similarity_unavailable": "유사도를 검사하지 않았습니다: Python 패키지 copydetect가 "
                                     "필요합니다 (pip install 'kinematics-lab[instructor]').",
    # -- lab.grading.plugin: 검사 하나의 피드백
    "report.input": "입력:",
    "report.expected": "기댓값:",
    "report.received": "받은 값:",
    "report.frame": "처음으로 어긋나는 좌표계: {frame}",
    "report.mistake": "추정되는 실수: {mistake}",
    "report.all_passed": "사례 {total}개를 모두 통과했습니다.",
    "report.some_passed": "사례 {total}개 중 {passed}개를 통과했습니다. 처음으로 틀린 사례 "
                          "({index}번째):",
    "report.more_failed_one": "(그 밖에 사례 {count}개가 더 틀렸습니다.)",
    "report.more_failed_many": "(그 밖에 사례 {count}개가 더 틀렸습니다.)",
    "report.uncredited_one": "{func}()이(가) 통과한 사례 {count}개에는 점수를 주지 않습니다. "
                             "{func}()은(는) 답이 다른 사례를 하나도 맞히지 못했고, 이 사례는 늘 "
                             "같은 값을 돌려주는 함수로도 통과할 수 있기 때문입니다. 답이 다른 "
                             "입력을 구별해 낼 때에만 맞힌 답이 점수가 됩니다.",
    "report.uncredited_many": "{func}()이(가) 통과한 사례 {count}개에는 점수를 주지 않습니다. "
                              "{func}()은(는) 답이 다른 사례를 하나도 맞히지 못했고, 이 사례들은 "
                              "늘 같은 값을 돌려주는 함수로도 통과할 수 있기 때문입니다. 답이 "
                              "다른 입력을 구별해 낼 때에만 맞힌 답이 점수가 됩니다.",
    "report.youden": "{func}(): {yes} {p}개 중 {tp}개, {no} {n}개 중 {tn}개를 맞혔습니다. "
                     "참/거짓 판별 함수는 사례의 TPR + TNR − 1 = {tp}/{p} + {tn}/{n} − 1 = {j}"
                     "만큼(최소 0) 점수를 받으므로, 한쪽으로만 답하면 점수가 없습니다.",
    "report.class_true": "답이 True인 사례",
    "report.class_false": "답이 False인 사례",
    "report.could_not_start": "검사를 시작하지 못했습니다: {error}",
    "report.could_not_finish": "검사를 끝내지 못했습니다: {error}",
    "report.not_run": "실행되지 않음: 이 검사에 이르기 전에 채점이 멈췄습니다.",
    "report.code_failed": "코드가 실패했습니다 ({kind})",
    "report.missing": "제출물에 {func}() 함수가 정의되어 있지 않습니다",
    "report.sandbox_timeout": "{func}()이(가) {seconds}초 안에 끝나지 않았습니다 (무한 "
                              "루프일까요?). 실행을 멈췄고 다시 실행하지 않습니다",
    "report.sandbox_disk": "{func}()이(가) 파일을 {mb} MB 넘게 썼습니다. 실행을 멈췄고 다시 "
                           "실행하지 않습니다",
    "report.sandbox_died": "{func}()을(를) 실행하던 프로세스가 죽었습니다 ({status}). 이 함수는 "
                           "다시 실행하지 않습니다",
    "report.sandbox_unreadable": "{func}()에 대한 작업 프로세스의 응답을 읽을 수 없습니다 "
                                 "({why}). 이 함수는 다시 실행하지 않습니다",
    "report.import_timeout": "제출물의 import가 {seconds}초 안에 끝나지 않았습니다 (최상위 "
                             "코드에 무한 루프가 있을까요?)",
    "report.import_disk": "제출물을 import하는 동안 파일을 {mb} MB 넘게 썼습니다",
    "report.import_died": "제출물을 import하는 동안 작업 프로세스가 끝났습니다 ({status})",
    "report.import_again": "호출이 실패한 뒤 제출물을 다시 import하지 못했습니다: {inner}",
    "report.import_failed": "제출물을 import하지 못했습니다: {inner}",
    "report.too_many_numbers": "함수가 숫자를 {count}개 넘게 돌려주었습니다",
    "report.returned": "함수가 숫자나 숫자 배열이 아닌 값을 돌려주었습니다: {what}",
    "report.not_numbers": "결과를 숫자 배열로 읽을 수 없습니다 ({why})",
    "report.result_deep": "결과의 중첩이 너무 깊습니다",
    "report.number_too_large": "float로 나타낼 수 없을 만큼 큰 숫자입니다",
    "report.sys_exit": "SystemExit: {value} (코드가 sys.exit를 호출했습니다)",
    "report.memory": "MemoryError (제출물은 메모리를 최대 {gb} GB까지 쓸 수 있습니다)",
    "report.not_in_grading": "채점 환경에는 {name}이(가) 없습니다: 채점기는 표준 라이브러리와 "
                             "numpy만으로 함수를 실행하므로 (자가 점검용 import는 채점에서 "
                             "제외됩니다), 채점되는 함수 안에서는 {name}을(를) 쓸 수 없습니다.",
    # -- lab.grading.grader: 어느 연습을 채점하는지, 채점이 왜 실패했는지
    "report.grading_failed": "채점에 실패했습니다",
    "report.not_graded": "채점되지 않음: {error}",
    "report.exercise_one": "연습 {numbers}",
    "report.exercise_many": "연습 {numbers}",
    "report.select_all_asked": "요청한 대로 모든 연습",
    "report.select_asked": "요청한 대로 {exercises} (--exercise)",
    "report.select_recorded": "노트북 메타데이터(kinematics_lab.exercise)에 기록된 대로 "
                              "{exercises}",
    "report.select_complete_one": "{exercises}: {note}제출물이 이 연습의 함수를 모두 "
                                  "정의합니다",
    "report.select_complete_many": "{exercises}: {note}제출물이 각 연습의 함수를 모두 "
                                   "정의합니다",
    "report.select_some_one": "{exercises}: {note}제출물이 이 연습의 함수 가운데 일부를 "
                              "정의합니다",
    "report.select_some_many": "{exercises}: {note}제출물이 이 연습들의 함수 가운데 일부를 "
                               "정의합니다",
    "report.select_none": "모든 연습: {note}제출물이 어느 연습의 함수도 정의하지 않습니다",
    "report.recorded_no_check": "{name}의 메타데이터(kinematics_lab.exercise)에는 "
                                "{exercises}이(가) 기록되어 있지만 그 연습의 검사가 없습니다. "
                                "--exercise N으로 채점하세요",
    "report.flag_recorded": "이 파일은 {recorded}용으로 기록되어 있습니다(메타데이터 "
                            "kinematics_lab.exercise): 과제인 {assignment} 기준으로 채점했습니다",
    "report.flag_defines": "이 파일은 {exercises}의 함수({functions})를 정의합니다: 과제인 "
                           "{assignment} 기준으로 채점했습니다",
    "report.run_exit": "검사 실행이 종료 코드 {code}(으)로 끝났습니다",
    "report.run_no_results": "검사 실행이 결과를 남기지 않았습니다",
    "report.run_unreadable": "검사 실행이 읽을 수 없는 결과를 남겼습니다 ({error})",
    "report.run_malformed": "검사 실행이 형식이 잘못된 결과를 남겼습니다 ({error})",
    "report.no_check_one": " ({exercises}에는 검사가 없음)",
    "report.no_check_many": " ({exercises}에는 검사가 없음)",
    "report.run_timeout": "검사가 {seconds}초 안에 끝나지 않았습니다",
    "report.grader_failed": "채점기가 이 파일에서 실패했습니다: {error}",
    # -- lab.grading.source: 제출물에서 채점에 쓰는 것, 파일을 읽을 수 없는 이유
    "report.source.cell": "셀 {cell}",
    "report.source.cell_line": "셀 {cell}, {line}행",
    "report.source.line": "{line}행",
    "report.source.the_file": "파일",
    "report.source.dropped": "{where}: {text}",
    "report.source.dropped_why": "{where}: {text} ({why})",
    "report.source.why_statement": "최상위 실행문",
    "report.source.why_main": 'if __name__ == "__main__" 블록',
    "report.source.why_shell": "셸 명령",
    "report.source.why_magic": "매직 명령",
    "report.source.why_help": "도움말 요청",
    "report.source.why_cell_magic_cell": "셀 매직이므로 셀 전체를 건너뜀",
    "report.source.why_cell_magic_file": "셀 매직이므로 파일 전체를 건너뜀",
    "report.source.why_cell_magic_kept": "셀 매직: 본문은 채점에 포함",
    "report.source.why_depth": "중첩이 채점기의 한도인 {limit}단계를 넘음",
    "report.source.why_deep": "채점기가 처리하기에는 중첩이 너무 깊음",
    "report.source.why_long_number": "채점기가 다시 쓸 수 없을 만큼 긴 숫자",
    "report.source.skipped_cell": "{where}: {reason} (셀 전체를 건너뜀)",
    "report.source.skipped_file": "{reason} (파일 전체를 건너뜀)",
    "report.source.syntax_at": "{kind}: {msg} ({line}행)",
    "report.source.syntax": "{kind}: {msg}",
    "report.source.parser_deep": "Python 파서가 처리하기에는 중첩이 너무 깊음",
    "report.source.cannot_parse": "파싱할 수 없음: {detail}",
    "report.source.parse_timeout": "{name}을(를) 파싱하는 데 {seconds}초가 넘게 걸려 채점기가 "
                                   "채점을 포기했습니다",
    "report.source.status_signal": "시그널 {signal}",
    "report.source.status_exit": "종료 코드 {code}",
    "report.source.parse_limits": "{name}을(를) 채점기의 한도({mb} MB, {seconds}초) 안에서 "
                                  "파싱하지 못했습니다 (파서 종료: {status})",
    "report.source.too_large_to_parse": "{name}은(는) 채점기가 파싱하기에 너무 크거나 중첩이 "
                                        "너무 깊습니다",
    "report.source.too_much_code": "{name}에 코드가 {chars}자 있습니다. 채점기는 최대 {limit}자"
                                   "까지 파싱합니다",
    "report.source.cannot_be_graded": "{name}은(는) 채점할 수 없습니다: {reason}",
    "report.source.link": "제출물 {path}은(는) 심볼릭 링크입니다. 채점기는 링크가 아닌 파일 "
                          "자체만 읽습니다",
    "report.source.no_such": "제출물이 없습니다: {path}",
    "report.source.cannot_read": "제출물 {path}을(를) 읽을 수 없습니다: {why}",
    "report.source.not_a_file": "제출물이 파일이 아닙니다: {path}",
    "report.source.no_suffix": "확장자 없음",
    "report.source.bad_suffix": "{name}은(는) 채점할 수 없습니다: 제출물은 .ipynb 노트북이나 "
                                ".py 파일이어야 합니다 ({suffix}이(가) 아니라)",
    "report.source.clear_outputs": " (노트북의 출력을 모두 지우고 다시 저장하세요)",
    "report.source.too_large": "{name}은(는) {size}바이트입니다. 채점기는 최대 {limit}바이트"
                               "(4 MB)까지의 제출물만 읽습니다{hint}",
    "report.source.not_utf8": "{name}은(는) UTF-8 텍스트가 아닙니다: {detail}",
    "report.source.json_deep": "{name}은(는) 채점기가 읽을 수 있는 노트북이 아닙니다: JSON의 "
                               "중첩이 너무 깊습니다",
    "report.source.json_memory": "{name}은(는) 채점기가 읽을 수 있는 노트북이 아닙니다: JSON을 "
                                 "읽는 데 메모리가 너무 많이 듭니다",
    "report.source.invalid_json": "{name}은(는) 노트북이 아닙니다 (올바르지 않은 JSON: {detail})",
    "report.source.no_cells": "{name}은(는) nbformat 4 노트북이 아닙니다 (셀 목록이 없음)",
    "report.source.no_exercise_record": '메타데이터 "{metadata}"에 연습 번호가 없습니다 '
                                        '({{"exercise": N}} 형식이어야 함)',
    # -- lab.grading.gradescope: run_autograder가 직접 쓰는 메시지
    "report.gs.no_file": "제출물에서 노트북(.ipynb)이나 Python 파일(.py)을 찾지 못했습니다.",
    "report.gs.refused": "이 제출물은 채점되지 않았습니다: 자동 채점기가 여러분의 코드가 "
                         "채점기와 격리되어 실행되는지 확인하지 못했으므로, 믿을 수 없는 점수를 "
                         "주는 대신 점수를 주지 않습니다. 담당 교수나 조교에게 알려 주세요. "
                         "제출물은 보관되어 있으며 다시 채점할 수 있습니다.",
    "report.gs.failed": "자동 채점기가 {name}을(를) 채점하지 못했습니다:",
    "report.gs.crashed": "자동 채점기가 이 제출물을 채점하기 전에 실패했습니다. 담당 교수나 "
                         "조교에게 알려 주세요.",
}
