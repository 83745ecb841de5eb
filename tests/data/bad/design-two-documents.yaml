survey: ../robust/survey.csv
---
survey: ../robust/survey.csv
