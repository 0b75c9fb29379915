"""lab.grading.similarity: 유사도 보고서 (강사용 HTML)."""

MESSAGES = {
    "similarity.lang": "ko",
    "similarity.title": "유사도 보고서: 복사된 코드 찾기",
    "similarity.explain": "점수는 한 제출물의 코드 가운데 다른 문서 하나(다른 학생의 제출물, "
                          "또는 실습 패키지 자체의 소스인 lab:<모듈>)에서도 발견되는 비율입니다 "
                          "(0~1). 변수 이름을 바꾸거나 함수 순서를 바꾼 코드도 같은 코드로 "
                          "봅니다. 배포된 시작 코드(starter code)와 반 학생 대부분이 똑같이 쓴 "
                          "코드는 셈에서 뺐습니다. 점수가 기준값 {threshold} 이상이면 "
                          "표시합니다. 표시는 점수를 바꾸지 않습니다: 강사가 직접 읽고 판단할 "
                          "자료입니다. 아래 코드는 비교한 형태(주석, docstring, import를 빼고 "
                          "최상위 정의를 정렬한 것)이며, 두 문서에 함께 있는 부분이 강조되어 "
                          "있습니다.",
    "similarity.none": "점수가 기준값 {threshold} 이상인 제출물이 없습니다.",
    "similarity.pair": "{a} ↔ {b}",
    "similarity.all": "모든 제출물의 점수",
    "similarity.submission": "제출물",
    "similarity.score": "점수",
    "similarity.partner": "가장 비슷한 문서",
    "similarity.omitted": "⋯ 공통 부분이 없는 {count}줄 생략 ⋯",
}
