MESSAGES = {
    "locale.example": "{name} is an example",
}
