# DICOM series
