"""lab.grading.classrun, gradebook, feedback, class_report: 수업 전체 채점의 진행, 성적표,
학생별 피드백, 수업 보고서 (강사와 학생이 읽는 글)."""

MESSAGES = {
    # -- 진행 상황과 중단
    "classrun.line": "[{k}/{total}] {name}  {score}  {status}  {seconds}초",
    "classrun.resumed": "이어서 채점합니다: {done}명은 성적표에 이미 있고 {left}명이 남았습니다.",
    "classrun.interrupted": "중단했습니다: {total}명 중 {done}명의 결과가 {csv}에 남아 있습니다. "
                            "같은 명령에 --resume을 붙이면 나머지를 채점합니다.",
    "classrun.interrupted_nocsv": "중단했습니다: {total}명 중 {done}명을 채점했지만 성적표는 "
                                  "쓰지 않았습니다 (--csv를 주면 결과가 바로바로 저장됩니다).",
    "classrun.interrupted_early": "중단했습니다 (Ctrl-C).",
    "classrun.no_csv_to_resume": "--resume은 이어서 채울 성적표가 필요합니다: --csv PATH를 "
                                 "주세요",
    # -- 성적표
    "classrun.missing_reason": "제출물이 없습니다: {folder} 폴더에 .ipynb나 .py 파일이 없습니다",
    "classrun.incomplete_row": "채점 중: {total}명 중 {done}명 완료 (중단되었다면 --resume으로 "
                               "이어서 채점하세요)",
    "classrun.status.full marks": "만점",
    "classrun.status.partial": "부분 점수",
    "classrun.status.not attempted": "시도하지 않음",
    "classrun.status.error": "오류",
    "classrun.status.missing": "미제출",
    "classrun.class_missing": ", 미제출 {count}명",
    "classrun.class_not_attempted": ", 시도하지 않은 제출물 {count}개",
    # -- 빈 노트북의 한 줄 보고서
    "classrun.not_attempted": "{name}: 아직 작성한 함수가 없습니다 ({functions}), 점수 "
                              "0/{top}. 함수를 작성한 뒤 다시 채점하세요.",
    # -- 학생별 피드백 (HTML)
    "classrun.feedback_title": "{name}: 채점 피드백",
    "classrun.feedback_score": "점수: {score}/{top}",
    "classrun.feedback_exercise": "연습 {n}: {got}/{top}",
    "classrun.feedback_check": "검사",
    "classrun.feedback_points": "점수",
    "classrun.feedback_details": "자세히",
    "classrun.feedback_passed": "통과",
    "classrun.feedback_missing": "제출물이 없어 채점하지 못했습니다.",
    # -- 수업 보고서 (HTML)
    "classrun.report_title": "수업 채점 보고서: 연습 {exercises}",
    "classrun.report_summary": "학생 {count}명, 채점된 제출물 {graded}개, 평균 {mean}/{top}, "
                               "중앙값 {median}",
    "classrun.report_distribution": "점수 분포",
    "classrun.report_axis_score": "점수 (만점 {top})",
    "classrun.report_axis_students": "학생 수",
    "classrun.report_checks": "검사별 통과율",
    "classrun.report_check": "검사",
    "classrun.report_passed": "통과",
    "classrun.report_rate": "통과율",
    "classrun.report_mistakes": "수업에서 많이 나온 실수 (채점기의 진단에서 셈)",
    "classrun.report_mistake": "{func}: {total}명 중 {count}명 — {mistake}",
    "classrun.report_no_mistakes": "진단된 실수가 없습니다.",
    "classrun.report_statuses": "상태별 학생 수",
}
