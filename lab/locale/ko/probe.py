"""lab.grading.isolation.probe: 보고서의 샌드박스 판정 한 줄."""

MESSAGES = {
    "probe.none": "없음",
    "probe.isolated": "격리됨 (감시 파일(canary) {tried}개 확인; 적용된 보호: {active})",
    "probe.not_verified": "격리를 확인하지 못했습니다: {error}",
    "probe.not_isolated": "격리되지 않음: 학생 코드가 다음에 접근할 수 있었습니다: {leaks} "
                          "(적용된 보호: {active})",
}
