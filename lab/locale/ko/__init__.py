"""Korean (the default): the lecture's terms (좌표계, 자세, 형상, 자가 점검); see lab.locale."""
