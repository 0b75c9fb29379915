MESSAGES = {
    "locale.example": "{name}은(는) 예시입니다",
}
