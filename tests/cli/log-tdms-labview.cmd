log labview/public/Digital_Input.tdms
