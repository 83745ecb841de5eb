bend
