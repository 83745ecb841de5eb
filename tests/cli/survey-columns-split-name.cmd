survey --columns md=DEPTH_X survey/depth-x-ft.csv
