# tests/data/dicom
