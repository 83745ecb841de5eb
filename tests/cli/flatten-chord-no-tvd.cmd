flatten survey/vertical.csv --method chord --from 300
