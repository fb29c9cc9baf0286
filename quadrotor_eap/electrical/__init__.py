"""electrical"""
